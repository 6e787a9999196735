// The registry of postprocessors: one list, in the order of the columns.

#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  template <int dim>
  std::vector<std::unique_ptr<Postprocessor<dim>>>
  make_postprocessors(const Sources<dim> &s)
  {
    std::vector<std::unique_ptr<Postprocessor<dim>>> list;
    const auto add = [&list](std::unique_ptr<Postprocessor<dim>> p)
    { list.push_back(std::move(p)); };
    add(make_solver_columns(s));
    add(make_flow_columns<dim>());
    if (s.adaptation)
      add(make_adaptivity_columns(s));
    if (s.box && s.box->moves())
      add(make_box_columns(s));
    if (s.free_surface)
      add(make_surface_columns(s));
    if (s.lagrangian)
    {
      add(make_particle_columns(s));
      if (s.scene->material_names.size() > 1)
        add(make_material_columns(s));
      add(make_stress_columns(s));
    }
    if (s.temperature_dofs)
      add(make_heat_flow_columns<dim>(s.entropy_viscosity, s.coupled));
    if (s.tracers)
      add(make_tracer_rows(s));
    if (s.reference)
      add(make_reference_error(s));
    if (s.nodal_velocity)
      add(make_nodal_velocity_file(s));
    if (s.scene->exact_solution)
      add(make_benchmark_errors(s));
    add(make_timing_columns(s));
    add(make_steady_state_columns(s));
    if (s.fields)
      add(make_field_output(s));
    add(make_progress_line(s));
    return list;
  }

  template std::vector<std::unique_ptr<Postprocessor<2>>>
  make_postprocessors<2>(const Sources<2> &);
  template std::vector<std::unique_ptr<Postprocessor<3>>>
  make_postprocessors<3>(const Sources<3> &);
} // namespace strata::Postprocess

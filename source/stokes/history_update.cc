#include <strata/fe/pressure_shapes.h>
#include <strata/fe/velocity_shapes.h>
#include <strata/stokes/history_update.h>

namespace strata::Stokes
{
  template <int dim>
  void
  update_particle_history(const FE::StokesDofs<dim>                        &dofs,
                          const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                          Swarm::Swarm<dim>                                &swarm,
                          const Rheology::MaterialModel<dim>               &model,
                          const double                                      time,
                          const double                                      dt,
                          const double                                      elastic_time_step,
                          const Energy::TemperatureAt<dim>                 &temperature)
  {
    if (!model.has_history())
      return;
    FE::VelocityShapes<dim>         shapes(dofs.fe());
    FE::PressureShapes<dim>         pressure_shapes(dofs.fe());
    std::vector<double>             values(dofs.fe().n_dofs_per_cell());
    std::vector<dealii::Point<dim>> reference;
    std::vector<double *>           history;
    Rheology::MaterialInputs<dim>   in;
    in.time              = time;
    in.elastic_time_step = elastic_time_step;
    const auto &layout   = swarm.layout();
    auto       &handler  = swarm.handler();

    for (const auto &cell : dofs.dof_handler().active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        const auto range = handler.particles_in_cell(cell);
        if (range.begin() == range.end())
          continue;
        reference.clear();
        history.clear();
        in.position.clear();
        in.material.clear();
        for (auto p = range.begin(); p != range.end(); ++p)
          {
            reference.push_back(p->get_reference_location());
            in.position.push_back(p->get_location());
            auto props = p->get_properties();
            in.material.push_back(static_cast<unsigned int>(props[layout.material.first]));
            history.push_back(props.data());
          }
        const unsigned int n = reference.size();
        shapes.reinit(cell, reference);
        pressure_shapes.reinit(reference);
        cell->get_dof_values(solution, values.begin(), values.end());
        in.strain_rate.resize(n);
        in.spin.resize(n);
        in.pressure.resize(n);
        in.history.assign(history.begin(), history.end());
        for (unsigned int q = 0; q < n; ++q)
          {
            const auto G      = shapes.velocity_gradient(q, values);
            in.strain_rate[q] = dealii::symmetrize(G);
            in.spin[q]        = 0.5 * (G - dealii::transpose(G));
            in.pressure[q]    = pressure_shapes.pressure(q, values);
          }
        if (temperature)
          temperature(cell, reference, in.temperature);
        model.update_history(in, dt, history);
      }
  }

  template void
  update_particle_history<2>(const FE::StokesDofs<2> &,
                             const dealii::TrilinosWrappers::MPI::BlockVector &,
                             Swarm::Swarm<2> &,
                             const Rheology::MaterialModel<2> &,
                             double, double, double, const Energy::TemperatureAt<2> &);
  template void
  update_particle_history<3>(const FE::StokesDofs<3> &,
                             const dealii::TrilinosWrappers::MPI::BlockVector &,
                             Swarm::Swarm<3> &,
                             const Rheology::MaterialModel<3> &,
                             double, double, double, const Energy::TemperatureAt<3> &);
} // namespace strata::Stokes

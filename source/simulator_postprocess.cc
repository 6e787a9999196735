// The Simulator's per-step statistics, progress line and output.

#include <strata/core/component_names.h>
#include <strata/core/input_error.h>
#include <strata/output/particle_writer.h>
#include <strata/postprocess/particle_statistics.h>
#include <strata/postprocess/solution_norms.h>
#include <strata/mesh/box.h>
#include <strata/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <iomanip>
#include <sstream>

namespace strata
{
  template <int dim>
  void
  Simulator<dim>::postprocess(const unsigned int step,
                              const double       time,
                              const double       dt,
                              const StepReport  &report,
                              const bool         write_fields)
  {
    const auto velocity = Postprocess::velocity_statistics(dofs, mapping, ghosted_solution);
    // The next time step comes from the speeds of a converged solve only: a
    // solve that did not converge ('On nonconvergence = warn') may have a
    // velocity of about zero, which would allow any step. The last
    // converged speeds stay (time_step() says so).
    speeds_from_failed_solve = !(report.linear.converged && report.nonlinear_converged);
    if (!speeds_from_failed_solve)
      {
        last_crossing_time = velocity.min_crossing_time;
        last_max_speed     = velocity.max_speed;
        last_speed_step    = step;
      }

    auto &s = statistics;
    s.set("step", step);
    s.set("time", time);
    s.set("dt", dt);
    s.set("dofs", static_cast<double>(dofs.dof_handler().n_dofs()));
    s.set("outer_iterations", report.outer_total);
    s.set("inner_iterations", report.inner_total);
    s.set("residual", report.linear.relative_residual);
    s.set("converged", report.linear.converged && report.nonlinear_converged ? 1. : 0.);
    if (scene.material_model->is_nonlinear())
      {
        s.set("nonlinear_iterations", report.nonlinear_iterations);
        s.set("nonlinear_change", report.nonlinear_change);
        s.set("nonlinear_history", report.nonlinear_history);
      }
    s.set("capped_time_steps", capped_steps);
    s.set("vrms", velocity.vrms);
    s.set("max_velocity", velocity.max_speed);
    if (box->moves())
      for (unsigned int d = 0; d < dim; ++d)
        {
          const std::string axis(1, "xyz"[d]);
          s.set("box_lower_" + axis, box->lower()[d]);
          s.set("box_upper_" + axis, box->upper()[d]);
        }
    if (lagrangian)
      {
        s.set("particles", static_cast<double>(census.n_particles));
        s.set("particles_min_per_cell", census.min_per_cell);
        s.set("particles_mean_per_cell", census.mean_per_cell);
        s.set("particles_max_per_cell", census.max_per_cell);
        s.set("particles_added", static_cast<double>(census.added));
        s.set("particles_split", static_cast<double>(census.split));
        s.set("particles_removed", static_cast<double>(census.removed));
        s.set("particles_lost", static_cast<double>(census.lost));
        s.set("particles_from_layout", static_cast<double>(census.from_layout));
        s.set("particle_properties", properties.n_properties());
        s.set("particle_advect_seconds", census.advect_seconds);
        s.set("particle_sort_seconds", census.sort_seconds);
        s.set("particle_control_seconds", census.control_seconds);
        s.set("particle_weights_seconds",
              dealii::Utilities::MPI::max(lagrangian->points().fit_seconds(), comm));
        s.set("cells_inexact_weights",
              static_cast<double>(
                dealii::Utilities::MPI::sum(lagrangian->points().n_inexact_cells(), comm)));
        if (scene.material_names.size() > 1)
          {
            // Volume and mean height of every material but the first (the
            // matrix), e.g. settling crystals.
            const auto c = Postprocess::material_centroids(lagrangian->swarm(),
                                                           scene.material_names.size());
            for (unsigned int m = 1; m < c.size(); ++m)
              {
                s.set(scene.material_names[m] + "_volume", c[m].first);
                s.set(scene.material_names[m] + "_mean_height", c[m].second[dim - 1]);
              }
          }
        if (scene.material_model->has_history())
          {
            const auto h = Postprocess::particle_history_statistics(lagrangian->swarm());
            constexpr unsigned int n = dealii::SymmetricTensor<2, dim>::n_independent_components;
            const auto components = Core::symmetric_tensor_components(dim);
            for (unsigned int k = 0; k < n; ++k)
              s.set("stress_" + components[k] + "_mean",
                    h.mean_stress[h.mean_stress.unrolled_to_component_indices(k)]);
            s.set("stress_II_max", h.max_stress_II);
            s.set("yielding_fraction", h.yielding_fraction);
            s.set("plastic_strain_max", h.max_plastic_strain);
          }
      }
    if (temperature)
      {
        const auto h = temperature->heat_flow(dofs.dof_handler(), ghosted_solution);
        s.set("temperature_mean", h.mean_temperature);
        s.set("temperature_min", h.min_temperature);
        s.set("temperature_max", h.max_temperature);
        for (const auto &[id, flux] : h.face_flux)
          s.set("heat_flux_" + Mesh::face_name(id, dim), flux);
        const unsigned int top = 2 * dim - 1, bottom = 2 * dim - 2;
        if (h.face_flux.count(top) && h.face_flux.count(bottom))
          s.set("nusselt", h.nusselt);
        current_nusselt = h.nusselt;
        for (unsigned int c = 0; c < h.corner_gradients.size(); ++c)
          s.set("q" + std::to_string(c + 1), h.corner_gradients[c]);
        s.set("temperature_iterations", temperature_report.iterations);
        s.set("temperature_seconds", temperature_report.seconds);
      }
    if (tracers)
      tracers->write(step, time, dofs.dof_handler(), mapping, ghosted_solution,
                     lagrangian ? &lagrangian->swarm() : nullptr);
    if (reference_velocity)
      s.set("velocity_error", reference_velocity->error(dofs, mapping, ghosted_solution));
    if (step == 0 && parameters.postprocess.write_nodal_velocity)
      Postprocess::write_nodal_velocity(dofs, mapping, ghosted_solution,
                                        parameters.run.output_directory + "/nodal_velocity.csv");
    if (scene.exact_solution)
      {
        const auto e =
          Postprocess::error_norms(dofs, mapping, ghosted_solution, *scene.exact_solution);
        s.set("u_L1", e.u_L1);
        s.set("u_L2", e.u_L2);
        s.set("p_L1", e.p_L1);
        s.set("p_L2", e.p_L2);
      }
    if (step == 0)
      s.set("setup_seconds", setup_seconds);
    s.set("assembly_seconds", assembly_seconds);
    s.set("preconditioner_seconds", report.linear.setup_seconds);
    s.set("solve_seconds", report.linear.solve_seconds);
    s.set("wall_seconds", wall_offset + wall_clock.wall_time());
    dealii::Utilities::System::MemoryStats memory;
    dealii::Utilities::System::get_memory_stats(memory);
    s.set("peak_memory_MB", dealii::Utilities::MPI::max(memory.VmHWM / 1024., comm));
    if (parameters.run.steady_tolerance > 0 && step > 0 && dt > 0)
      {
        const auto rate = [dt](double now, double before) {
          return now != 0 ? std::abs(now - before) / (std::abs(now) * dt) : 0.;
        };
        double r = rate(velocity.vrms, last_vrms);
        if (temperature)
          r = std::max(r, rate(current_nusselt, last_nusselt));
        steady_steps = r < parameters.run.steady_tolerance ? steady_steps + 1 : 0;
        s.set("rate_of_change", r);
      }
    last_vrms    = velocity.vrms;
    last_nusselt = current_nusselt;
    s.write_row();

    if (write_fields && parameters.output.write_fields)
      {
        const std::string &dir = parameters.run.output_directory;
        pvd.add(time, 0, fields.write(step, time, dofs, mapping, ghosted_solution, cell_fields,
                                      scene.material_names,
                                      temperature ? &temperature->dof_handler() : nullptr,
                                      temperature ? &temperature->solution() : nullptr));
        if (lagrangian)
          pvd.add(time, 1, Output::write_particles(lagrangian->swarm(), scene.material_names,
                                                   dir, step, time, comm));
        // The index only after its files are complete; a failed write stops
        // every rank.
        std::string problem;
        if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
          try
            {
              pvd.write();
            }
          catch (const Core::RunError &e)
            {
              problem = e.what();
            }
        problem = dealii::Utilities::MPI::broadcast(comm, problem, 0);
        if (!problem.empty())
          throw Core::RunError(problem);
      }

    std::ostringstream line;
    line << "step " << std::setw(4) << step << "  t " << std::setw(10) << std::setprecision(4)
         << time << "  dt " << std::setw(10) << dt << "  solver " << std::setw(3)
         << report.outer_total << " (" << report.inner_total << " inner, residual "
         << std::setprecision(2) << std::scientific << report.linear.relative_residual
         << std::defaultfloat << ")";
    if (scene.material_model->is_nonlinear())
      line << "  nonlinear " << report.nonlinear_iterations;
    line << "  vrms " << std::setprecision(5) << velocity.vrms << "  wall " << std::fixed
         << std::setprecision(1) << wall_offset + wall_clock.wall_time() << " s" << std::defaultfloat;
    pcout << line.str() << std::endl;
  }

  template <int dim>
  void
  Simulator<dim>::report_fallback_cells(const unsigned int step) const
  {
    if (!lagrangian)
      return;
    const auto &local = lagrangian->points().fallback_cells();
    const auto  n     = dealii::Utilities::MPI::sum(local.size(), comm);
    if (n == 0)
      return;
    const auto firsts = dealii::Utilities::MPI::all_gather(
      comm,
      local.empty() ? std::vector<dealii::Point<dim>>() :
                      std::vector<dealii::Point<dim>>{local.front()});
    for (const auto &f : firsts)
      if (!f.empty())
        {
          pcout << "Warning: step " << step << ": " << n
                << " cell(s) had no particles at assembly (the first centred at " << f.front()
                << "); they were integrated with Gauss points and the initial material "
                   "layout. Raise 'Particles/Minimum particles per cell' or lower the "
                   "Courant number."
                << std::endl;
          break;
        }
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace strata

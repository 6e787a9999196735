// The Simulator's postprocessing: the postprocessors of the run and what
// they read, run on each step's state before the statistics row; the banner
// of the run.

#include <algorithm>
#include <cstdio>
#include <deal.II/base/mpi.h>
#include <strata/postprocess/solution_norms.h>
#include <strata/simulator.h>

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
    time_stepper.observe(step, velocity.min_crossing_time, velocity.max_speed, report.converged());

    Postprocess::StepState<dim> state;
    state.step         = step;
    state.time         = time;
    state.dt           = dt;
    state.dofs         = &dofs;
    state.mapping      = &mapping;
    state.solution     = &ghosted_solution;
    state.report       = &report;
    state.velocity     = &velocity;
    state.census       = lagrangian ? &census : nullptr;
    state.write_fields = write_fields && parameters.output.write_fields;
    Energy::HeatFlow heat_flow;
    if (temperature)
    {
      // On a moving mesh the heat flow's residual takes the mesh velocity
      // of the flow now (that of the next step, with the last step's
      // length for a surface's diffusion), not that of the last step.
      prepare_mesh_velocity(step, time, dt, false);
      heat_flow         = temperature->heat_flow(dofs.dof_handler(), ghosted_solution);
      state.heat_flow   = &heat_flow;
      state.temperature = &temperature_report;
    }
    for (const auto &p : postprocessors)
      p->execute(state, statistics);
    statistics.write_row();
  }

  template <int dim>
  void
  Simulator<dim>::make_postprocessors()
  {
    Postprocess::Sources<dim> sources;
    sources.comm             = comm;
    sources.out              = &pcout;
    sources.output_directory = &parameters.run.output_directory;
    sources.scene            = &scene;
    sources.time_stepper     = &time_stepper;
    sources.steady_state     = &steady_state;
    sources.box              = box.get();
    sources.free_surface     = free_surface.get();
    sources.lagrangian       = lagrangian.get();
    sources.tracers          = tracers.get();
    sources.reference        = reference_velocity.get();
    sources.nodal_velocity   = parameters.postprocess.write_nodal_velocity;
    if (temperature)
    {
      sources.temperature_dofs = &temperature->dof_handler();
      sources.temperature      = &temperature->solution();
      sources.temperature_at   = temperature->field_at();
      sources.entropy_viscosity =
        parameters.temperature.stabilization == Energy::Stabilization::entropy_viscosity;
      sources.coupled = parameters.temperature.coupling_iterations > 1;
    }
    if (parameters.output.write_fields)
    {
      sources.fields      = &fields;
      sources.pvd         = &pvd;
      sources.cell_fields = &cell_fields;
    }
    sources.wall_clock    = &wall_clock;
    sources.wall_offset   = &wall_offset;
    sources.setup_seconds = &setup_seconds;
    if (parameters.adaptivity.enabled())
    {
      sources.adaptation    = &adaptation;
      sources.adapt_seconds = &adapt_seconds;
    }
    postprocessors = Postprocess::make_postprocessors(sources);
  }

  template <int dim>
  void
  Simulator<dim>::print_banner() const
  {
    pcout << "Strata: " << dim << "D, " << FE::to_string(dofs.element()) << ", "
          << triangulation.n_global_active_cells() << " cells, " << dofs.dof_handler().n_dofs()
          << " DoFs (" << dofs.n_velocity_dofs() << " velocity, " << dofs.n_pressure_dofs()
          << " pressure), " << dealii::Utilities::MPI::n_mpi_processes(comm) << " MPI rank(s)";
    if (scene.benchmark_name != "none")
      pcout << ", benchmark " << scene.benchmark_name;
    if (lagrangian)
    {
      // What each particle stores: only what the scene's physics needs.
      const auto &swarm = parameters.swarm;
      pcout << ", " << census.n_particles << " particles (" << Swarm::to_string(swarm.weights)
            << " weights";
      if (swarm.reconstruction_degree > 0)
        pcout << " with the " << (swarm.reconstruction_degree == 2 ? "quadratic" : "linear")
              << " coefficient reconstruction"
              << (swarm.mixed_weights != swarm.weights ?
                    ", " + Swarm::to_string(swarm.mixed_weights) + " in mixed cells" :
                    std::string());
      pcout << "; " << properties.n_properties() << " properties:";
      for (const auto &name : properties.names())
        pcout << " " << name;
      pcout << ")";
    }
    if (temperature)
      pcout << ", temperature Q" << temperature->dof_handler().get_fe().degree << " ("
            << temperature->dof_handler().n_dofs() << " DoFs)";
    // Estimated before the mesh existed (the constructor).
    char memory[128];
    std::snprintf(memory,
                  sizeof(memory),
                  ", estimated memory %.3g GB of %.3g GB available per rank",
                  memory_estimate.bytes_per_rank / 1e9,
                  available_memory.bytes / 1e9);
    pcout << memory;
    if (parameters.adaptivity.enabled())
      pcout << (memory_estimate.at_cell_limit ?
                  " (at 'Adaptivity/Maximum number of cells')" :
                  " (of the initial mesh; the mesh adapts: 'Adaptivity/Maximum number of cells' "
                  "bounds it)");
    pcout << std::endl;
    // On several ranks, the partition: what each rank owns of the Stokes
    // DoFs and the ghost values it receives at every update of a ghosted
    // vector (the halo exchange; doc/scaling.md).
    const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    if (ranks > 1)
    {
      const auto  &handler = dofs.dof_handler();
      const double owned   = handler.locally_owned_dofs().n_elements();
      const double ghosts  = dofs.locally_relevant_dofs().n_elements() - owned;
      const auto   o       = dealii::Utilities::MPI::min_max_avg(owned, comm);
      const auto   g       = dealii::Utilities::MPI::min_max_avg(ghosts, comm);
      const auto   share   = dealii::Utilities::MPI::max(ghosts / std::max(owned, 1.), comm);
      char         line[256];
      std::snprintf(line,
                    sizeof(line),
                    "Partition: owned DoFs per rank %.0f to %.0f, ghost DoFs per rank %.0f to "
                    "%.0f (at most %.1f%% of the rank's owned)",
                    o.min,
                    o.max,
                    g.min,
                    g.max,
                    100 * share);
      pcout << line << std::endl;
    }
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace strata

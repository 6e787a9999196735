// The Simulator's checkpoints: which of its objects a checkpoint keeps, and
// the three places a run meets one (a checkpoint due after a step, a stop
// signal during a solve, --resume); what is written and read is
// Checkpoint::write_checkpoint and Checkpoint::Resume (doc/restart.md).

#include <deal.II/base/timer.h>
#include <strata/checkpoint/stop_signal.h>
#include <strata/core/input_error.h>
#include <strata/run_output.h>
#include <strata/simulator.h>

namespace strata
{
  template <int dim>
  Checkpoint::RunState<dim>
  Simulator<dim>::run_state()
  {
    Checkpoint::RunState<dim> state;
    state.triangulation      = &triangulation;
    state.stokes_dofs        = &dofs.dof_handler();
    state.element            = FE::to_string(dofs.element());
    state.solution           = &solution;
    state.ghosted_solution   = &ghosted_solution;
    state.swarm              = lagrangian ? &lagrangian->swarm() : nullptr;
    state.census             = &census;
    state.temperature        = temperature.get();
    state.temperature_report = &temperature_report;
    state.time_stepper       = &time_stepper;
    state.steady_state       = &steady_state;
    state.box                = box.get();
    state.free_surface       = free_surface.get();
    state.statistics         = &statistics;
    state.pvd                = &pvd;
    state.tracers            = tracers.get();
    state.resolved           = &resolved;
    return state;
  }

  template <int dim>
  void
  Simulator<dim>::write_checkpoint(const unsigned int step, const double time, const double dt)
  {
    Checkpoint::write_checkpoint<dim>(checkpoints,
                                      run_state(),
                                      step,
                                      time,
                                      dt,
                                      wall_clock.wall_time() + wall_offset,
                                      comm,
                                      pcout);
  }

  template <int dim>
  void
  Simulator<dim>::resume(unsigned int &step, double &time, double &dt)
  {
    dealii::Timer                 timer;
    const Checkpoint::Resume<dim> from(checkpoints,
                                       resolved,
                                       FE::to_string(dofs.element()),
                                       comm,
                                       pcout);
    const unsigned int            n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    if (free_surface && from.ranks() != n_ranks && !from.keeps_free_surface())
      Core::throw_input_error(reader,
                              "Boundary conditions/Top",
                              "is a free surface, whose moved vertices this checkpoint (written "
                              "by an older Strata) keeps rank by rank: resume on the " +
                                std::to_string(from.ranks()) +
                                " rank(s) that wrote it (this run has " + std::to_string(n_ranks) +
                                ")");
    // Accepted: only now is anything written into the output directory.
    prepare_output(parameters, reader, resolved, checkpoints, tracers != nullptr, true, comm);
    step        = from.step;
    time        = from.time;
    dt          = from.dt;
    wall_offset = from.wall_seconds;
    from.restore_time_state(run_state());
    if (const unsigned int applied = time_stepper.n_applied_changes(); applied > 0)
      scene.material_model =
        Scenes::make_material_model<dim>(parameters.scene.timed.changes[applied - 1].materials,
                                         parameters.swarm.enabled() ? &properties : nullptr);
    from.restore_mesh(parameters.scene.box, run_state());
    if (free_surface)
    {
      free_surface->setup();
      surface_step = dt;
    }
    setup_modules(false);
    from.restore_fields(run_state(), parameters.output.write_fields);
    pcout << from.summary(timer.wall_time()) << std::endl;
  }

  template <int dim>
  StepReport
  Simulator<dim>::solve_or_checkpoint(const unsigned int step, const double time, const double dt)
  {
    if (!parameters.checkpoint.on_signal)
      return solve(step, time);
    // The step's initial guess, for a checkpoint of the state before the
    // step if a signal interrupts the solve (Checkpoint::StopSignal).
    const dealii::TrilinosWrappers::MPI::BlockVector initial_guess = solution;
    try
    {
      return solve(step, time);
    }
    catch (const Checkpoint::Interrupted &e)
    {
      solution         = initial_guess;
      ghosted_solution = solution;
      pcout << "The " << e.what() << " of step " << step << " was interrupted" << std::endl;
      write_checkpoint(step, time, dt);
      throw Checkpoint::Stopped(Checkpoint::Schedule::interrupted_message(step, time, e.what()));
    }
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace strata

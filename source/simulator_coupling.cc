// The Simulator's temperature step and its coupling to the flow: one
// temperature solve with the velocity at the start of the step, or the
// fixed-point iterations of flow and temperature within the step, repeated
// with half the step until they converge (doc/method.md section 7,
// "Coupling of flow and temperature").

#include <limits>
#include <strata/checkpoint/stop_signal.h>
#include <strata/simulator.h>

namespace strata
{
  template <int dim>
  double
  Simulator<dim>::step_temperature(const unsigned int step, const double time, double dt)
  {
    const auto        &stokes_dofs = dofs.dof_handler();
    const unsigned int most        = parameters.temperature.coupling_iterations;
    if (most == 1)
    {
      temperature_report = temperature->step(step, stokes_dofs, ghosted_solution, time, dt);
      return dt;
    }
    // The flow at the start of the step: the first temperature solve's
    // velocity, and what tracers, particles and their history move with.
    const dealii::TrilinosWrappers::MPI::BlockVector start         = solution;
    const auto                                       restore_start = [&]()
    {
      solution         = start;
      ghosted_solution = solution;
    };
    dealii::TrilinosWrappers::MPI::Vector previous;
    while (true)
    {
      Energy::TemperatureReport total =
        temperature->step(step, stokes_dofs, ghosted_solution, time, dt);
      double change = std::numeric_limits<double>::infinity();
      // Whether the iterations ended without their fixed point but not for
      // want of iterations: a stop signal, or a flow solve that did not
      // converge. The step keeps the temperature of the last velocity, and
      // the next step's solve meets the same signal (and writes the
      // checkpoint) or the same failure (and 'On nonconvergence' decides).
      bool converged = false, ended = false;
      while (total.coupling_iterations < most)
      {
        previous = temperature->solution();
        try
        {
          // The flow of the new temperature at the end of the step.
          ended = !solve_flow(step + 1, time + dt).converged();
        }
        catch (const Checkpoint::Interrupted &)
        {
          ended = true;
        }
        if (ended)
          break;
        temperature->undo_step();
        const Energy::TemperatureReport again =
          temperature->step(step, stokes_dofs, ghosted_solution, time, dt);
        total.iterations += again.iterations;
        total.seconds += again.seconds;
        total.max_artificial_viscosity = again.max_artificial_viscosity;
        ++total.coupling_iterations;
        change = temperature->change_since(previous);
        if (change <= parameters.temperature.coupling_tolerance)
        {
          converged = true;
          break;
        }
      }
      if (converged || ended)
      {
        total.coupling_change = change;
        temperature_report    = total;
        if (converged)
        {
          time_stepper.coupling_converged();
          next_initial_guess =
            std::make_unique<dealii::TrilinosWrappers::MPI::BlockVector>(solution);
        }
        restore_start();
        return dt;
      }
      // Out of iterations: the step again, shorter.
      temperature->undo_step();
      restore_start();
      time_stepper.coupling_failed(time, dt, shortest_box_side());
      dt = time_step(time);
      prepare_mesh_velocity(step, time, dt, false);
    }
  }

  template <int dim>
  void
  Simulator<dim>::prepare_mesh_velocity(const unsigned int step,
                                        const double       time,
                                        const double       dt,
                                        const bool         observe)
  {
    if (free_surface)
    {
      free_surface->set_box_motion(box->point_velocity(time, dt));
      if (observe)
        free_surface_velocity(step, time, dt);
      else
        free_surface->compute_velocity(dofs.dof_handler(), ghosted_solution, dt, false);
      if (temperature)
        temperature->set_mesh_velocity(free_surface->mesh_velocity());
    }
    else if (temperature && box->moves())
      temperature->set_mesh_velocity(box->mesh_velocity(time, dt));
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace strata

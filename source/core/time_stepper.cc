#include <algorithm>
#include <cmath>
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/core/time_stepper.h>

namespace strata::Core
{
  TimeStepper::TimeStepper(const RunParameters                     &parameters,
                           const bool                               particles,
                           const double                             elastic_time_step,
                           std::vector<double>                      change_times,
                           std::function<void(const std::string &)> note)
      : parameters(parameters)
      , particles(particles)
      , elastic_time_step(elastic_time_step)
      , change_times(std::move(change_times))
      , note(std::move(note))
  {
  }

  void
  TimeStepper::observe(const unsigned int step,
                       const double       crossing_time,
                       const double       max_speed,
                       const bool         converged)
  {
    // A solve that did not converge ('On nonconvergence = warn') may have a
    // velocity of about zero, which would allow any step.
    last_failed   = !converged;
    observed_step = step;
    if (!converged)
      return;
    last_crossing_time = crossing_time;
    last_max_speed     = max_speed;
    last_speed_step    = step;
  }

  double
  TimeStepper::next(const double time, const double shortest_side)
  {
    const auto &run = parameters;
    if (last_failed)
    {
      if (last_speed_step == dealii::numbers::invalid_unsigned_int && run.fixed_time_step <= 0)
        throw RunError(
          "the solve at t = " + format_number(time) +
          " did not converge, and no earlier solve did, so there is no velocity to take "
          "the time step from ('On nonconvergence = warn' lets the run go on, but not "
          "with a step chosen from an unconverged velocity). Make the first solve "
          "converge, or set 'Time/Fixed time step'");
      note("Note: the solve at t = " + format_number(time) +
           " did not converge; the next time step is taken from the velocity of " +
           (last_speed_step == dealii::numbers::invalid_unsigned_int ?
              std::string("no solve (the fixed step)") :
              "step " + std::to_string(last_speed_step)) +
           ", the last that converged");
    }
    double dt =
      run.fixed_time_step > 0 ? run.fixed_time_step : run.courant_number * last_crossing_time;
    if (run.max_time_step > 0)
      dt = std::min(dt, run.max_time_step);
    // Each cap is announced the first time it acts and counted in
    // statistics.csv ('capped_time_steps'):
    // - with particles, a fixed step that would carry them across more than
    //   one cell is cut to Courant number 1 (the limit 'Time/Courant
    //   number' has with particles);
    // - in every scene a step carries the fastest point at most a quarter
    //   of the box's shortest side: flow and temperature are coupled
    //   explicitly (one Stokes solve per step), and longer steps make the
    //   coupled solution oscillate or diverge without any solver failing
    //   (Blankenbach 1a on 16 x 16 at Courant number 100: Nu off by 47%).
    //   With the iterated coupling the whole side, or what the last step
    //   whose iterations failed left (box_fraction).
    const auto cap = [&](const double limit, const std::string &why)
    {
      if (!(dt > limit))
        return;
      if (capped_steps == 0)
      {
        std::ostringstream text;
        text << "Note: at t = " << time << " the time step " << dt << " would carry the " << why
             << "; steps are capped at " << limit
             << " while the flow is this fast (the count of capped steps is in "
                "statistics.csv, 'capped_time_steps')";
        note(text.str());
      }
      ++capped_steps;
      dt = limit;
    };
    if (particles && run.fixed_time_step > 0 && last_crossing_time > 0)
      cap(last_crossing_time,
          "fastest particles " + format_number(dt / last_crossing_time) +
            " cells (Courant number 1 is the most particles allow)");
    if (last_max_speed > 0)
      cap(box_fraction * shortest_side / last_max_speed,
          "fastest point " + format_number(dt * last_max_speed / shortest_side) +
            " of the box's shortest side (" +
            (!iterated ? std::string("a quarter is the most the explicit coupling "
                                     "of the flow and the step allows") :
                         "at most " + format_number(box_fraction) + " with the iterated coupling") +
            ")");
    // Land on the time of the next timed change.
    if (next_change < change_times.size() && change_times[next_change] > time &&
        time + dt * (1 + 1e-3) >= change_times[next_change])
      dt = change_times[next_change] - time;
    // The stored elastic stress advances by dt/dte of an elastic step
    // (the paper's eq. 30): the advection step never exceeds dte.
    if (elastic_time_step > 0)
      dt = std::min(dt, elastic_time_step);
    // Reach the end time exactly, without a sliver of a last step (a step
    // of round-off length would make the temperature system singular).
    if (run.end_time > 0 && time + dt * (1 + 1e-3) >= run.end_time)
      dt = run.end_time - time;
    if (!std::isfinite(dt))
      dt = 0;
    if (dt <= 0 && run.end_time > 0)
      throw RunError("the time step at step " + std::to_string(observed_step) +
                     " is zero, so 'End time' cannot be reached");
    return dt;
  }

  void
  TimeStepper::coupling_failed(const double time, const double dt, const double shortest_side)
  {
    const double carried = last_max_speed > 0 ? dt * last_max_speed / shortest_side : box_fraction;
    box_fraction         = 0.5 * std::min(carried, box_fraction);
    if (!(box_fraction >= 1e-6))
      throw RunError(
        "the iterations of flow and temperature of the step from t = " + format_number(time) +
        " did not converge even with a step of " + format_number(dt) +
        ". Raise 'Temperature/Coupling iterations' or 'Temperature/Coupling "
        "tolerance', or check the scene's buoyancy and viscosity");
    ++coupling_retries;
    if (coupling_retries <= 3)
      note("Note: the iterations of flow and temperature of the step " + format_number(dt) +
           " from t = " + format_number(time) +
           " did not converge; the step is repeated with half its length, and the next steps "
           "carry the fastest point at most " +
           format_number(box_fraction) +
           " of the box's shortest side (1.2 times more after each step whose iterations "
           "converge)" +
           (coupling_retries == 3 ? "; further retries are counted in statistics.csv, "
                                    "'coupling_retries'" :
                                    ""));
  }

  void
  TimeStepper::coupling_converged()
  {
    // Halved on a failure, grown by 1.2 on a success: the steps stay near
    // the longest whose iterations converge (a fast transient at the start
    // does not keep them short).
    box_fraction = std::min(1.0, 1.2 * box_fraction);
  }

  std::vector<unsigned int>
  TimeStepper::due_changes(const double time)
  {
    std::vector<unsigned int> due;
    while (next_change < change_times.size() && change_times[next_change] <= time * (1 + 1e-12))
      due.push_back(next_change++);
    return due;
  }

  void
  TimeStepper::visit_state(StateVisitor &v)
  {
    v.visit("last_crossing_time", last_crossing_time);
    v.visit("last_max_speed", last_max_speed);
    v.visit("last_speed_step", last_speed_step);
    v.visit("capped_steps", capped_steps);
    v.visit("next_change", next_change);
    v.visit("box_fraction", box_fraction);
    v.visit("coupling_retries", coupling_retries);
  }
  bool
  TimeStepper::finished(const unsigned int step, const double time) const
  {
    const bool steps_done = parameters.max_steps > 0 && step >= parameters.max_steps;
    const bool time_done  = parameters.end_time > 0 ? time >= parameters.end_time * (1 - 1e-12) :
                                                      parameters.max_steps == 0;
    return steps_done || time_done;
  }
} // namespace strata::Core

#include <strata/checkpoint/schedule.h>
#include <strata/checkpoint/stop_signal.h>

namespace strata::Checkpoint
{
  Schedule::Due
  Schedule::after_step(const unsigned int step, const double wall_seconds) const
  {
    Due due;
    due.stop            = parameters.on_signal && StopSignal::requested(comm);
    const bool by_steps = parameters.step_interval > 0 && step % parameters.step_interval == 0;
    const bool by_wall =
      parameters.wall_interval > 0 &&
      dealii::Utilities::MPI::broadcast(comm,
                                        wall_seconds - last_written >= parameters.wall_interval,
                                        0);
    due.write = due.stop || by_steps || by_wall;
    return due;
  }

  std::string
  Schedule::stop_message(const unsigned int step, const double time)
  {
    return std::string("stopped by ") + StopSignal::name(StopSignal::received()) + " after step " +
           std::to_string(step - 1) + " (t = " + std::to_string(time) +
           ") with a checkpoint; continue with --resume";
  }

  std::string
  Schedule::interrupted_message(const unsigned int step, const double time, const std::string &loop)
  {
    return std::string("stopped by ") + StopSignal::name(StopSignal::received()) + " during step " +
           std::to_string(step) + " (its " + loop +
           " was interrupted) with a checkpoint of the state before it (t = " +
           std::to_string(time) + "); continue with --resume";
  }
} // namespace strata::Checkpoint

#include <strata/checkpoint/checkpoint_parameters.h>
#include <strata/core/input_error.h>

namespace strata::Checkpoint
{
  void
  CheckpointParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpoints");
    prm.declare_entry("Steps between checkpoints",
                      "0",
                      dealii::Patterns::Integer(0),
                      "Write a checkpoint (into checkpoints/ of the output "
                      "directory) after every this many time steps. 0: not by "
                      "step count. 'strata FILE.prm --resume' continues from "
                      "the newest complete checkpoint.");
    prm.declare_entry("Wall time between checkpoints",
                      "0",
                      dealii::Patterns::Double(0),
                      "Write a checkpoint after the step during which this "
                      "much wall-clock time (in seconds) has passed since the "
                      "start or the last checkpoint. 0: not by wall time.");
    prm.declare_entry("Number of checkpoints kept",
                      "2",
                      dealii::Patterns::Integer(1),
                      "Checkpoint slots kept on disk. A new checkpoint is "
                      "written into a new folder, checked, and only then the "
                      "oldest beyond this number is deleted; a resume falls "
                      "back to an older slot when the newest is damaged.");
    prm.declare_entry("Checkpoint on signal",
                      "true",
                      dealii::Patterns::Bool(),
                      "On SIGTERM, SIGINT or SIGUSR1 (e.g. from a batch "
                      "system before its time limit; under mpirun send "
                      "SIGUSR1, which Open MPI forwards to every rank), finish "
                      "the current step, write a checkpoint and stop with exit "
                      "status 5. false: the signal ends the run at once, "
                      "without a checkpoint.");
    prm.leave_subsection();
  }

  void
  CheckpointParameters::parse_parameters(dealii::ParameterHandler &prm,
                                         const Core::PrmReader    &reader)
  {
    prm.enter_subsection("Checkpoints");
    step_interval = prm.get_integer("Steps between checkpoints");
    wall_interval = prm.get_double("Wall time between checkpoints");
    n_slots       = prm.get_integer("Number of checkpoints kept");
    on_signal     = prm.get_bool("Checkpoint on signal");
    prm.leave_subsection();
    if (n_slots > 1000)
      Core::throw_input_error(reader,
                              "Checkpoints/Number of checkpoints kept",
                              "is " + std::to_string(n_slots) + "; keep at most 1000 checkpoints");
  }
} // namespace strata::Checkpoint

#pragma once

#include <deal.II/base/parameter_handler.h>
#include <strata/core/prm_reader.h>

namespace strata::Checkpoint
{
  /** Subsection "Checkpoints": when to write checkpoints and how many to keep.
   */
  struct CheckpointParameters
  {
    /** Write a checkpoint every this many time steps (0: never by step count).
     */
    unsigned int step_interval = 0;
    /** Write a checkpoint once this much wall time (s) has passed since the
     * last one (0: never by wall time). */
    double wall_interval = 0;
    /** Checkpoints kept; the oldest is deleted once a newer one is complete. */
    unsigned int n_slots = 2;
    /** SIGTERM, SIGINT and SIGUSR1 finish the step, write a checkpoint and
     * stop. */
    bool on_signal = true;

    /** Whether any trigger writes checkpoints during the run. */
    bool
    enabled() const
    {
      return step_interval > 0 || wall_interval > 0;
    }

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm, const Core::PrmReader &reader);
  };
} // namespace strata::Checkpoint

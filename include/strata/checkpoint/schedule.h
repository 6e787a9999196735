#pragma once

#include <deal.II/base/mpi.h>
#include <strata/checkpoint/checkpoint_parameters.h>
#include <string>

namespace strata::Checkpoint
{
  /**
   * When a run writes its checkpoints: after a complete step every
   * 'Step interval' steps, every 'Wall time interval' seconds of wall time,
   * and on a stop signal (then the run stops). The decisions agree on every
   * rank: the wall time is rank 0's.
   */
  class Schedule
  {
  public:
    Schedule(const CheckpointParameters &parameters, MPI_Comm comm)
        : parameters(parameters)
        , comm(comm)
    {
    }

    /** What is due after the step that brought the run to @p step, at
     * @p wall_seconds of the run (collective). */
    struct Due
    {
      bool write = false;
      bool stop  = false;
    };
    Due
    after_step(unsigned int step, double wall_seconds) const;

    /** A checkpoint was written at @p wall_seconds. */
    void
    written(const double wall_seconds)
    {
      last_written = wall_seconds;
    }

    /** The message of a stop on signal after step @p step (reaching time
     * @p time), once the checkpoint is written. */
    static std::string
    stop_message(unsigned int step, double time);

    /** The message of a stop on signal during step @p step (at @p time),
     * whose @p loop was interrupted, once the checkpoint of the state
     * before the step is written. */
    static std::string
    interrupted_message(unsigned int step, double time, const std::string &loop);

  private:
    const CheckpointParameters &parameters;
    MPI_Comm                    comm;
    double                      last_written = 0;
  };
} // namespace strata::Checkpoint

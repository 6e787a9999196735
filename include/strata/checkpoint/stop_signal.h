#pragma once

#include <mpi.h>
#include <stdexcept>
#include <string>

namespace strata::Checkpoint
{
  /**
   * Thrown (on every rank) after the checkpoint of a stop on signal: the run
   * ends with exit status 5 and can be continued with --resume.
   */
  class Stopped : public std::runtime_error
  {
  public:
    explicit Stopped(const std::string &message)
        : std::runtime_error(message)
    {
    }
  };

  /**
   * A clean stop on request: after install(), SIGTERM, SIGINT and SIGUSR1
   * only set a flag (the handler does nothing else, as a signal handler
   * must); the time loop asks requested() once per step, which combines the
   * flags of all ranks, so that every rank stops after the same step.
   */
  class StopSignal
  {
  public:
    /** Catch the signals (once per process; later calls do nothing). */
    static void
    install();

    /** Whether any rank has received a signal (collective). */
    static bool
    requested(MPI_Comm comm);

    /** The signal received on this rank, 0 if none. */
    static int
    received();

    /** The name of a signal number (e.g. "SIGTERM"). */
    static const char *
    name(int signal);
  };
} // namespace strata::Checkpoint

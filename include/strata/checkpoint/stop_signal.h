#pragma once

#include <functional>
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
   * Thrown collectively (on every rank, from the same iteration) by a loop
   * inside a step, such as the Krylov or the Picard iterations, once
   * StopSignal::stop_now_requested(comm) is true: the step is abandoned and
   * Simulator::run() writes a checkpoint of the state at the start of the
   * step instead (see StopSignal).
   */
  class Interrupted : public std::runtime_error
  {
  public:
    /** @p where names the loop for the messages, e.g. "Stokes solve" or
     * "nonlinear iterations". */
    explicit Interrupted(const std::string &where)
        : std::runtime_error(where)
    {
    }
  };

  /**
   * A clean stop on request.
   *
   * After install(), the first SIGTERM, SIGINT or SIGUSR1 sets a flag and
   * (on rank 0) writes at once, with write(2), "strata: SIGINT received:
   * finishing step N, then checkpointing; press Ctrl-C again to stop now".
   * The time loop asks requested() once per step, which combines the flags
   * of all ranks, so that every rank stops after the same step; it keeps N
   * current with set_step(). A second signal of any of the three writes one
   * line and ends the process at once with _exit(128 + signal): 130 for
   * SIGINT, 143 for SIGTERM, 138 for SIGUSR1, without a checkpoint (a
   * checkpoint being written is left as a `.writing-*` folder, which is
   * never read). The handler calls only async-signal-safe functions: the
   * messages are formatted in place from the step number, a volatile
   * sig_atomic_t.
   *
   * **Contract for loops inside a step** (the Krylov iterations through
   * their SolverControl, the Picard iterations): a stalled solve must not
   * keep the first signal waiting. Such a loop calls
   * stop_now_requested(comm) once per iteration, on every rank at the same
   * iteration (it is an MPI_Allreduce of one int, a few microseconds; the
   * answer is the same on every rank), and when it is true it throws
   * Interrupted on every rank, without changing any state but the solution
   * vector it iterates on. run() then restores the step's initial guess,
   * writes the checkpoint of the state at the start of the step (the
   * resumed run repeats the whole step) and stops with exit status 5.
   * stop_now_requested() without an argument is the local flag, a read of
   * a sig_atomic_t: cheap enough for any loop, but ranks may differ in it,
   * so it must not decide a branch that contains collective calls.
   */
  class StopSignal
  {
  public:
    /**
     * Catch the signals (once per process; later calls only change
     * @p announce). With @p announce (rank 0), the first signal is
     * acknowledged on stderr at once.
     */
    static void
    install(bool announce);

    /** The step now computed, named by the acknowledgement. */
    static void
    set_step(unsigned int step);

    /** Whether any rank has received a signal (collective). */
    static bool
    requested(MPI_Comm comm);

    /** Whether this rank has received a signal (local, async-signal-safe). */
    static bool
    stop_now_requested();

    /**
     * Whether any rank has received a signal (collective: one
     * MPI_Allreduce of an int; call it on every rank at the same point).
     */
    static bool
    stop_now_requested(MPI_Comm comm);

    /**
     * The check of the contract above for the loop named @p where: a
     * callback that throws Interrupted(where) on every rank once
     * stop_now_requested(comm) is true (collective).
     */
    static std::function<void()>
    interruption_check(MPI_Comm comm, const std::string &where);

    /** The signal received on this rank, 0 if none. */
    static int
    received();

    /** The name of a signal number (e.g. "SIGTERM"). */
    static const char *
    name(int signal);
  };
} // namespace strata::Checkpoint

#include <csignal>
#include <deal.II/base/mpi.h>
#include <strata/checkpoint/stop_signal.h>

namespace strata::Checkpoint
{
  namespace
  {
    volatile std::sig_atomic_t last_signal = 0;
    bool                       installed   = false;

    extern "C" void
    remember(const int signal)
    {
      last_signal = signal;
    }
  } // namespace

  void
  StopSignal::install()
  {
    if (installed)
      return;
    installed               = true;
    struct sigaction action = {};
    action.sa_handler       = remember;
    sigemptyset(&action.sa_mask);
    // Restart interrupted system calls (file writes, MPI's polling).
    action.sa_flags = SA_RESTART;
    for (const int s : {SIGTERM, SIGINT, SIGUSR1})
      sigaction(s, &action, nullptr);
  }

  bool
  StopSignal::requested(MPI_Comm comm)
  {
    return dealii::Utilities::MPI::logical_or(last_signal != 0, comm);
  }

  int
  StopSignal::received()
  {
    return last_signal;
  }

  const char *
  StopSignal::name(const int signal)
  {
    switch (signal)
    {
      case SIGTERM:
        return "SIGTERM";
      case SIGINT:
        return "SIGINT";
      case SIGUSR1:
        return "SIGUSR1";
      default:
        return "a signal";
    }
  }
} // namespace strata::Checkpoint

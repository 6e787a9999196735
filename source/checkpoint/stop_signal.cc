#include <csignal>
#include <deal.II/base/mpi.h>
#include <strata/checkpoint/stop_signal.h>
#include <unistd.h>

namespace strata::Checkpoint
{
  namespace
  {
    volatile std::sig_atomic_t last_signal = 0;
    volatile std::sig_atomic_t n_signals   = 0;
    volatile std::sig_atomic_t step_now    = 0;
    volatile std::sig_atomic_t announce    = 0;
    bool                       installed   = false;

    /** A bounded string for the handler: no allocation, no locale. */
    struct Line
    {
      char         text[256];
      unsigned int length = 0;

      void
      add(const char *s)
      {
        while (*s && length < sizeof(text))
          text[length++] = *s++;
      }

      void
      add(long n)
      {
        char         digits[24];
        unsigned int k = 0;
        if (n < 0)
          n = 0;
        do
        {
          digits[k++] = static_cast<char>('0' + n % 10);
          n /= 10;
        } while (n > 0 && k < sizeof(digits));
        while (k > 0 && length < sizeof(text))
          text[length++] = digits[--k];
      }

      void
      write_out() const
      {
        // Nothing to be done if stderr is gone.
        [[maybe_unused]] const auto written = ::write(STDERR_FILENO, text, length);
      }
    };

    extern "C" void
    remember(const int signal)
    {
      n_signals = n_signals + 1;
      if (n_signals == 1)
      {
        last_signal = signal;
        if (announce)
        {
          Line l;
          l.add("\nstrata: ");
          l.add(StopSignal::name(signal));
          l.add(" received: finishing step ");
          l.add(static_cast<long>(step_now));
          l.add(", then checkpointing; ");
          l.add(signal == SIGINT ? "press Ctrl-C again" : "send the signal again");
          l.add(" to stop now, without a checkpoint\n");
          l.write_out();
        }
        return;
      }
      if (announce)
      {
        Line l;
        l.add("\nstrata: second ");
        l.add(StopSignal::name(signal));
        l.add(": stopped at once during step ");
        l.add(static_cast<long>(step_now));
        l.add(", without a checkpoint\n");
        l.write_out();
      }
      ::_exit(128 + signal);
    }
  } // namespace

  void
  StopSignal::install(const bool announce_on_this_rank)
  {
    announce = announce_on_this_rank ? 1 : 0;
    if (installed)
      return;
    installed               = true;
    struct sigaction action = {};
    action.sa_handler       = remember;
    sigemptyset(&action.sa_mask);
    // The three signals are blocked while the handler runs, so that two
    // arriving together count as two, one after the other.
    for (const int s : {SIGTERM, SIGINT, SIGUSR1})
      sigaddset(&action.sa_mask, s);
    // Restart interrupted system calls (file writes, MPI's polling).
    action.sa_flags = SA_RESTART;
    for (const int s : {SIGTERM, SIGINT, SIGUSR1})
      sigaction(s, &action, nullptr);
  }

  void
  StopSignal::set_step(const unsigned int step)
  {
    step_now = static_cast<std::sig_atomic_t>(step);
  }

  bool
  StopSignal::requested(MPI_Comm comm)
  {
    return dealii::Utilities::MPI::logical_or(last_signal != 0, comm);
  }

  bool
  StopSignal::stop_now_requested()
  {
    return last_signal != 0;
  }

  bool
  StopSignal::stop_now_requested(MPI_Comm comm)
  {
    int local = last_signal != 0 ? 1 : 0, any = 0;
    MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_MAX, comm);
    return any != 0;
  }

  std::function<void()>
  StopSignal::interruption_check(MPI_Comm comm, const std::string &where)
  {
    return [comm, where]()
    {
      if (stop_now_requested(comm))
        throw Interrupted(where);
    };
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

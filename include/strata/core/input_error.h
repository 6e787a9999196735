#pragma once

#include <stdexcept>
#include <string>

namespace strata::Core
{
  /**
   * A mistake in the user's input: an unknown or misspelt parameter, an
   * unparsable value, a missing file or an inconsistent combination.
   *
   * The message is complete as it stands (it names the file, the line or
   * parameter and what was expected) and is printed once, by rank 0, without
   * a backtrace. Every rank parses the same input, so every rank throws the
   * same InputError and the run ends with a non-zero exit code and no MPI
   * abort.
   */
  class InputError : public std::runtime_error
  {
  public:
    explicit InputError(const std::string &message)
        : std::runtime_error(message)
    {
    }
  };

  /**
   * A run that cannot continue for a physical or numerical reason that is not
   * a programming error: a solver that did not converge, a NaN in a solution,
   * a cell without integration points. Thrown collectively (on every rank),
   * printed by rank 0; output already written is kept.
   */
  class RunError : public std::runtime_error
  {
  public:
    explicit RunError(const std::string &message)
        : std::runtime_error(message)
    {
    }
  };
} // namespace strata::Core

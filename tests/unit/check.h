#pragma once

// A minimal checking harness for the unit tests: every check prints the
// measured and the expected number, and main returns the failure count.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace strata::test
{
  /** Write @p text to @p file as it is (no newline added): input files for the tests. */
  inline void
  write(const std::string &file, const std::string &text)
  {
    std::ofstream out(file, std::ios::binary);
    out << text;
  }

  inline int failures = 0;

  /** |value - expected| <= tolerance (absolute). */
  inline bool
  check_near(const std::string &what,
             const double       value,
             const double       expected,
             const double       tolerance)
  {
    const bool ok = std::abs(value - expected) <= tolerance;
    std::printf("%-4s %-52s %.10g (expected %.10g, tolerance %.3g)\n",
                ok ? "ok" : "FAIL",
                what.c_str(),
                value,
                expected,
                tolerance);
    if (!ok)
      ++failures;
    return ok;
  }

  /** |value - expected| <= tolerance |expected| (relative). */
  inline bool
  check_relative(const std::string &what,
                 const double       value,
                 const double       expected,
                 const double       tolerance)
  {
    const bool ok = std::abs(value - expected) <= tolerance * std::abs(expected);
    std::printf("%-4s %-52s %.10g (expected %.10g, relative tolerance %.3g)\n",
                ok ? "ok" : "FAIL",
                what.c_str(),
                value,
                expected,
                tolerance);
    if (!ok)
      ++failures;
    return ok;
  }

  inline bool
  check_true(const std::string &what, const bool condition)
  {
    std::printf("%-4s %s\n", condition ? "ok" : "FAIL", what.c_str());
    if (!condition)
      ++failures;
    return condition;
  }

  inline int
  summary()
  {
    std::printf("%d failure(s)\n", failures);
    return failures == 0 ? 0 : 1;
  }
} // namespace strata::test

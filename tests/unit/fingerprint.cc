// Core::Fingerprint, which decides whether the Stokes matrix is kept: equal
// sequences give equal fingerprints; a change of one unit in the last
// place, of the sign of zero, of the order or of the length changes it.

#include "check.h"

#include <cmath>
#include <cstdint>
#include <strata/core/fingerprint.h>
#include <vector>

using namespace strata;
using namespace strata::test;

namespace
{
  std::uint64_t
  of(const std::vector<double> &values)
  {
    Core::Fingerprint f;
    for (const double v : values)
      f.add(v);
    return f.value();
  }
} // namespace

int
main()
{
  const std::vector<double> a = {1.0, 0.25, 3e-7, 1e12};
  check_true("equal sequences, equal fingerprints", of(a) == of(a));
  auto ulp = a;
  ulp[2]   = std::nextafter(ulp[2], 1.0);
  check_true("one unit in the last place changes it", of(ulp) != of(a));
  check_true("-0 and +0 differ (bits, not values)", of({0.0}) != of({-0.0}));
  check_true("the order matters", of({1.0, 2.0}) != of({2.0, 1.0}));
  check_true("a trailing zero changes it", of({1.0}) != of({1.0, 0.0}));
  Core::Fingerprint counted;
  counted.add(std::uint64_t(3));
  Core::Fingerprint other;
  other.add(std::uint64_t(4));
  check_true("integers too", counted.value() != other.value());
  return summary();
}

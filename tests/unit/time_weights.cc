// The temperature step's time weights without a mesh (Energy::TimeWeights):
// variable-step BDF2 is exact for a quadratic in time, and on
// dT/dt = -T with steps that alternate between two lengths (ratio 1.5,
// inside the zero-stability bound 1 + sqrt 2 of variable-step BDF2) it
// converges at order 2 (the theta scheme at 0.5 also, at 1 order 1); after
// a step three times shorter it falls back to backward Euler.

#include "check.h"

#include <cmath>
#include <strata/energy/time_weights.h>

using namespace strata;
using namespace strata::Energy;
using namespace strata::test;

namespace
{
  /** T(1) of dT/dt = -T, T(0) = 1, with n steps alternating 0.8 h, 1.2 h. */
  double
  decay(const TimeScheme scheme, const double theta, const unsigned int n)
  {
    const double h = 1.0 / n;
    double       T = 1, T_old = 1, previous = 0;
    for (unsigned int i = 0; i < n; ++i)
    {
      const double dt = (i % 2 == 0 ? 0.8 : 1.2) * h;
      const auto   w  = TimeWeights::of(scheme, theta, dt, previous);
      // (a0 T' + a1 T + a2 T_old)/dt = -(theta T' + (1 - theta) T)
      const double next =
        (-(w.a1 * T + w.a2 * T_old) / dt - (1 - w.theta) * T) / (w.a0 / dt + w.theta);
      T_old    = T;
      T        = next;
      previous = dt;
    }
    return T;
  }

  double
  order(const TimeScheme scheme, const double theta)
  {
    const double e1 = std::abs(decay(scheme, theta, 40) - std::exp(-1.));
    const double e2 = std::abs(decay(scheme, theta, 80) - std::exp(-1.));
    return std::log2(e1 / e2);
  }
} // namespace

int
main()
{
  {
    // T = 3 + 2 t - 5 t^2 at t = -dtp - dt, -dt, 0: dt T'(0) = 2 dt.
    const double dt = 0.3, dtp = 0.7;
    const auto   w = TimeWeights::of(TimeScheme::bdf2, 0.5, dt, dtp);
    const auto   T = [](const double t) { return 3 + 2 * t - 5 * t * t; };
    check_near("BDF2 weights sum to zero", w.a0 + w.a1 + w.a2, 0, 1e-14);
    check_near("BDF2 exact on a quadratic, omega = 3/7",
               w.a0 * T(0) + w.a1 * T(-dt) + w.a2 * T(-dt - dtp),
               2 * dt,
               1e-14);
    check_near("BDF2 implicit", w.theta, 1, 0);
    const auto first = TimeWeights::of(TimeScheme::bdf2, 0.5, dt, 0);
    check_near("BDF2 first step is backward Euler: a0", first.a0, 1, 0);
    check_near("BDF2 first step is backward Euler: a2", first.a2, 0, 0);
    const auto jump = TimeWeights::of(TimeScheme::bdf2, 0.5, dt, dt / 3);
    check_near("BDF2 after a step 3x shorter: backward Euler", jump.a2, 0, 0);
    const auto uniform = TimeWeights::of(TimeScheme::bdf2, 0.5, dt, dt);
    check_near("BDF2 uniform: a0 = 3/2", uniform.a0, 1.5, 1e-15);
    check_near("BDF2 uniform: a2 = 1/2", uniform.a2, 0.5, 1e-15);
  }
  check_near("BDF2 order, alternating steps", order(TimeScheme::bdf2, 0.5), 2, 0.1);
  check_near("Crank-Nicolson order", order(TimeScheme::theta, 0.5), 2, 0.1);
  check_near("backward Euler order", order(TimeScheme::theta, 1), 1, 0.1);
  return failures;
}

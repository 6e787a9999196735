#pragma once

#include <strata/energy/temperature_parameters.h>

namespace strata::Energy
{
  /**
   * The weights of one temperature step (doc/method.md section 7):
   * dT/dt at t_{n+1} ~ (a0 T^{n+1} + a1 T^n + a2 T^{n-1}) / dt, and the
   * spatial operator L taken as theta L(T^{n+1}) + (1 - theta) L(T^n).
   */
  struct TimeWeights
  {
    double a0 = 1, a1 = -1, a2 = 0, theta = 1;

    /** The largest step ratio dt / previous_dt that BDF2 takes. */
    static constexpr double max_ratio = 2.4;

    /**
     * For a step @p dt after a step @p previous_dt (0: there is no
     * T^{n-1}, the first step or the first after a start from a file).
     * BDF2 with omega = dt / previous_dt:
     * a0 = (1 + 2 omega)/(1 + omega), a1 = -(1 + omega),
     * a2 = omega^2/(1 + omega), exact for T quadratic in time; its first
     * step is backward Euler, and so is a step more than max_ratio times
     * longer than the one before (variable-step BDF2 is zero-stable only
     * for omega < 1 + sqrt 2; such jumps follow a step shortened to land
     * on a timed change or an output time). The theta scheme: a0 = 1,
     * a1 = -1.
     */
    static TimeWeights
    of(const TimeScheme scheme, const double theta, const double dt, const double previous_dt)
    {
      TimeWeights w;
      if (scheme == TimeScheme::theta)
      {
        w.theta = theta;
        return w;
      }
      if (previous_dt > 0 && dt > 0 && dt <= max_ratio * previous_dt)
      {
        const double omega = dt / previous_dt;
        w.a0               = (1 + 2 * omega) / (1 + omega);
        w.a1               = -(1 + omega);
        w.a2               = omega * omega / (1 + omega);
      }
      return w;
    }
  };
} // namespace strata::Energy

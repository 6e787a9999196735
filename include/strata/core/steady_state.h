#pragma once

#include <strata/core/state_visitor.h>

namespace strata::Core
{
  /**
   * Detects a steady state (doc/method.md, time stepping): over a trailing
   * window that holds at least @p steps steps and spans at least
   * @p window_fraction of the time run so far, the relative range
   * (max - min) / |x| of the rms velocity (and of the Nusselt number, when
   * there is one) stays below the tolerance ('Time/Steady state
   * tolerance', per time unit; 0: never) times the window's length: the
   * mean relative rate of change over the window is below the tolerance.
   * A value outside that range restarts the window at it; while the
   * window is shorter than the required span, the range may be the
   * tolerance times that span.
   *
   * The window that grows with the time run is what keeps an oscillating
   * run from being called steady: a fixed count of steps can fall inside
   * the flat part of a slow oscillation (at a maximum or minimum the rate
   * passes through zero), a span of 5% of the run time cannot unless the
   * oscillation's amplitude is below about tolerance times its period.
   * And a range rather than a rate per step is what lets a run with short
   * steps end: the Stokes solve leaves noise of about its tolerance from
   * step to step, which a rate per step divides by dt (Blankenbach 1b on
   * 16 x 16: vrms noise 1e-7, dt 7e-4, rates 1e-5 to 9e-5 forever).
   *
   * Pure logic without a mesh, unit-tested in tests/unit/steady_state.cc.
   */
  class SteadyState
  {
  public:
    explicit SteadyState(double tolerance, unsigned int steps = 10, double window_fraction = 0.05);

    /**
     * The values of @p step at @p time, reached by a step @p dt; @p nusselt
     * 0 when the scene has none. Returns the relative rate of change of
     * this step, the larger of the two (0 for the first step or when the
     * test is off; for the statistics, the test itself uses the window).
     */
    double
    observe(unsigned int step, double time, double dt, double vrms, double nusselt);

    /** Whether the window is long enough and flat enough. */
    bool
    reached() const;

    bool
    enabled() const
    {
      return tolerance > 0;
    }

    double
    tolerance_value() const
    {
      return tolerance;
    }

    unsigned int
    required_steps() const
    {
      return steps;
    }

    double
    required_fraction() const
    {
      return window_fraction;
    }

    /** The time at which the current window started (the last value
     * outside the allowed range). */
    double
    window_start() const
    {
      return start_time;
    }

    /** Visit the state a checkpoint keeps. */
    void
    visit_state(StateVisitor &visitor);

  private:
    /** Start an empty window at @p time with the values @p vrms, @p nusselt. */
    void
    restart(double time, double vrms, double nusselt);

    const double       tolerance;
    const unsigned int steps;
    const double       window_fraction;
    double             last_vrms = 0, last_nusselt = 0, current_nusselt = 0;
    /** The window: its start, its step count, the time of the last value,
     * and the extremes of vrms and Nusselt number inside it. */
    double       start_time = 0, last_time = 0;
    unsigned int steady_steps = 0;
    double       vrms_min = 0, vrms_max = 0, nusselt_min = 0, nusselt_max = 0;
  };
} // namespace strata::Core

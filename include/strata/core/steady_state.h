#pragma once

#include <strata/core/state_visitor.h>

namespace strata::Core
{
  /**
   * Detects a steady state (doc/method.md, time stepping): the relative
   * rates of change of the rms velocity (and of the Nusselt number, when
   * there is one), |x_n - x_{n-1}| / (|x_n| dt), stay below the tolerance
   * ('Time/Steady state tolerance'; 0: never) over a trailing window that
   * holds at least @p steps steps and spans at least @p window_fraction of
   * the time run so far, and the relative range (max - min) / |x| of each
   * quantity over that window stays below tolerance times its length.
   *
   * The window that grows with the time run is what keeps an oscillating
   * run from being called steady: a fixed count of steps can fall inside
   * the flat part of a slow oscillation (at a maximum or minimum the rate
   * passes through zero), a span of 5% of the run time cannot unless the
   * oscillation's amplitude is below tolerance times its period.
   * A rate at or above the tolerance restarts the window.
   *
   * Pure logic without a mesh, unit-tested in tests/unit/steady_state.cc.
   */
  class SteadyState
  {
  public:
    explicit SteadyState(double tolerance, unsigned int steps = 10, double window_fraction = 0.05);

    /**
     * The values of @p step at @p time, reached by a step @p dt; @p nusselt
     * 0 when the scene has none. Returns the rate of change (0 for the
     * first step or when the test is off).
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

    /** The time at which the current window started (the last step whose
     * rate was at or above the tolerance). */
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

#pragma once

#include <strata/core/state_visitor.h>

namespace strata::Core
{
  /**
   * Detects a steady state: the relative rates of change of the rms
   * velocity (and of the Nusselt number, when there is one),
   * |x_n - x_{n-1}| / (|x_n| dt), stay below the tolerance for a number of
   * consecutive steps ('Time/Steady state tolerance'; 0: never).
   */
  class SteadyState
  {
  public:
    explicit SteadyState(double tolerance, unsigned int steps = 10);

    /**
     * The values of @p step, reached by a step @p dt; @p nusselt 0 when
     * the scene has none. Returns the rate of change (0 for the first step
     * or when the test is off).
     */
    double
    observe(unsigned int step, double dt, double vrms, double nusselt);

    /** Whether the rates stayed small for the required number of steps. */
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

    /** Visit the state a checkpoint keeps. */
    void
    visit_state(StateVisitor &visitor);

  private:
    const double       tolerance;
    const unsigned int steps;
    double             last_vrms = 0, last_nusselt = 0, current_nusselt = 0;
    unsigned int       steady_steps = 0;
  };
} // namespace strata::Core

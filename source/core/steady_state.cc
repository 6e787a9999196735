#include <algorithm>
#include <cmath>
#include <strata/core/steady_state.h>

namespace strata::Core
{
  SteadyState::SteadyState(const double tolerance, const unsigned int steps)
      : tolerance(tolerance)
      , steps(steps)
  {
  }

  double
  SteadyState::observe(const unsigned int step,
                       const double       dt,
                       const double       vrms,
                       const double       nusselt)
  {
    current_nusselt = nusselt;
    double r        = 0;
    if (tolerance > 0 && step > 0 && dt > 0)
    {
      const auto rate = [dt](const double now, const double before)
      { return now != 0 ? std::abs(now - before) / (std::abs(now) * dt) : 0.; };
      r            = std::max(rate(vrms, last_vrms), rate(current_nusselt, last_nusselt));
      steady_steps = r < tolerance ? steady_steps + 1 : 0;
    }
    last_vrms    = vrms;
    last_nusselt = current_nusselt;
    return r;
  }

  bool
  SteadyState::reached() const
  {
    return tolerance > 0 && steady_steps >= steps;
  }

  void
  SteadyState::visit_state(StateVisitor &v)
  {
    v.visit("last_vrms", last_vrms);
    v.visit("last_nusselt", last_nusselt);
    v.visit("current_nusselt", current_nusselt);
    v.visit("steady_steps", steady_steps);
  }
} // namespace strata::Core

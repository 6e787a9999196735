#include <algorithm>
#include <cmath>
#include <strata/core/steady_state.h>

namespace strata::Core
{
  SteadyState::SteadyState(const double       tolerance,
                           const unsigned int steps,
                           const double       window_fraction)
      : tolerance(tolerance)
      , steps(steps)
      , window_fraction(window_fraction)
  {
  }

  void
  SteadyState::restart(const double time, const double vrms, const double nusselt)
  {
    start_time   = time;
    steady_steps = 0;
    vrms_min = vrms_max = vrms;
    nusselt_min = nusselt_max = nusselt;
  }

  double
  SteadyState::observe(const unsigned int step,
                       const double       time,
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
      r = std::max(rate(vrms, last_vrms), rate(current_nusselt, last_nusselt));
      if (r < tolerance)
      {
        ++steady_steps;
        vrms_min    = std::min(vrms_min, vrms);
        vrms_max    = std::max(vrms_max, vrms);
        nusselt_min = std::min(nusselt_min, nusselt);
        nusselt_max = std::max(nusselt_max, nusselt);
      }
      else
        restart(time, vrms, nusselt);
    }
    else if (tolerance > 0)
      restart(time, vrms, nusselt);
    last_vrms    = vrms;
    last_nusselt = current_nusselt;
    last_time    = time;
    return r;
  }

  bool
  SteadyState::reached() const
  {
    if (tolerance <= 0 || steady_steps < steps)
      return false;
    const double span = last_time - start_time;
    if (span <= 0 || span < window_fraction * last_time)
      return false;
    const auto flat = [&](const double lo, const double hi, const double now)
    { return now == 0 || (hi - lo) <= tolerance * span * std::abs(now); };
    return flat(vrms_min, vrms_max, last_vrms) && flat(nusselt_min, nusselt_max, last_nusselt);
  }

  void
  SteadyState::visit_state(StateVisitor &v)
  {
    v.visit("last_vrms", last_vrms);
    v.visit("last_nusselt", last_nusselt);
    v.visit("current_nusselt", current_nusselt);
    v.visit("steady_steps", steady_steps);
    v.visit("steady_window_start", start_time);
    v.visit("steady_last_time", last_time);
    v.visit("steady_vrms_min", vrms_min);
    v.visit("steady_vrms_max", vrms_max);
    v.visit("steady_nusselt_min", nusselt_min);
    v.visit("steady_nusselt_max", nusselt_max);
  }
} // namespace strata::Core

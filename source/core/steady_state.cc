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
      r           = std::max(rate(vrms, last_vrms), rate(current_nusselt, last_nusselt));
      vrms_min    = std::min(vrms_min, vrms);
      vrms_max    = std::max(vrms_max, vrms);
      nusselt_min = std::min(nusselt_min, nusselt);
      nusselt_max = std::max(nusselt_max, nusselt);
      // The range the window may hold: the tolerance times its length, and
      // while it is shorter than the required span, times that span (so
      // that round-off and solver noise from step to step, which a rate
      // per step divides by dt, does not restart it).
      const double allowed = tolerance * std::max(time - start_time, window_fraction * time);
      const auto   within  = [allowed](const double lo, const double hi, const double now)
      { return now == 0 || hi - lo <= allowed * std::abs(now); };
      if (within(vrms_min, vrms_max, vrms) && within(nusselt_min, nusselt_max, nusselt))
        ++steady_steps;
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
    return span > 0 && span >= window_fraction * last_time;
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

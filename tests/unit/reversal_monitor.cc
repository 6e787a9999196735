// The reversal monitor without a mesh (Core::ReversalMonitor): a mode that
// an explicit step overshoots, h <- q h with q < -1 (explicit Euler at dt
// above twice the relaxation time), is reported after three growing
// reversals; one with -1 < q < 0 (over-stepped but stable), a smooth decay
// and a growth without reversal are not, nor are reversals below the
// significance (solver noise), nor a change that turns by a right angle
// each step.

#include "check.h"

#include <cmath>
#include <strata/core/reversal_monitor.h>

using namespace strata;
using namespace strata::test;

namespace
{
  /** Steps of h <- q h from h = 1 until the monitor reports (0: never in
   * @p n steps). */
  unsigned int
  steps_to_report(const double q, const double significance, const unsigned int n = 40)
  {
    Core::ReversalMonitor monitor(significance);
    double                h = 1, last_change = 0;
    for (unsigned int step = 1; step <= n; ++step)
    {
      const double change = (q - 1) * h;
      h += change;
      if (step > 1)
        monitor.observe(change * last_change, std::abs(change), std::abs(last_change));
      last_change = change;
      if (monitor.unstable())
        return step;
    }
    return 0;
  }
} // namespace

int
main()
{
  // d_1 .. d_4: the third growing reversal is seen at the fourth change.
  check_near("overshooting mode q = -1.5 reported at step", steps_to_report(-1.5, 0), 4, 0);
  check_near("barely unstable q = -1.05 reported at step", steps_to_report(-1.05, 0), 4, 0);
  check_near("over-stepped but stable q = -0.8: never", steps_to_report(-0.8, 0), 0, 0);
  check_near("smooth decay q = 0.9: never", steps_to_report(0.9, 0), 0, 0);
  check_near("growth without reversal q = 1.5: never", steps_to_report(1.5, 0), 0, 0);
  // |d_n| = 2.5 * 1.5^(n-1): below 10 until d_5 = 12.7, so the count
  // starts at the fifth change.
  check_near("reversals below the significance do not count", steps_to_report(-1.5, 10), 7, 0);
  {
    // A change that turns by 90 degrees each step while growing.
    Core::ReversalMonitor monitor;
    double                last     = 1;
    bool                  reported = false;
    for (unsigned int step = 0; step < 10; ++step)
    {
      const double norm = last * 1.5;
      monitor.observe(0., norm, last);
      reported = reported || monitor.unstable();
      last     = norm;
    }
    check_true("a turning, growing change: never", !reported);
  }
  {
    Core::ReversalMonitor monitor;
    monitor.observe(-2, 2, 1);
    monitor.observe(-8, 4, 2);
    monitor.reset();
    monitor.observe(-32, 8, 4);
    check_true("reset() starts the count again", monitor.reversals() == 1 && !monitor.unstable());
  }
  return failures;
}

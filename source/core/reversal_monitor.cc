#include <strata/core/reversal_monitor.h>

namespace strata::Core
{
  void
  ReversalMonitor::observe(const double dot, const double norm, const double last_norm)
  {
    const bool reversed_and_grew =
      norm > significance && last_norm > 0 && norm > last_norm && dot < -0.5 * norm * last_norm;
    count = reversed_and_grew ? count + 1 : 0;
  }
} // namespace strata::Core

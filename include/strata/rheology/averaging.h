#pragma once

#include <string>
#include <vector>

namespace strata::Rheology
{
  /**
   * How the viscosities of the integration points of one cell are combined.
   * With `none`, every point keeps its own value. The others replace all
   * values of the cell by one weighted mean; harmonic averaging is the
   * robust choice at high contrast (it is exact for layers in series).
   */
  enum class Averaging
  {
    none,
    arithmetic,
    harmonic,
    geometric
  };

  /** Parse "none", "arithmetic", "harmonic" or "geometric". */
  Averaging
  parse_averaging(const std::string &name);

  std::string
  to_string(Averaging averaging);

  /**
   * The weighted mean of @p values with weights @p weights:
   * arithmetic sum w v / sum w; harmonic sum w / sum (w / v); geometric
   * exp(sum w log v / sum w). Weights must be non-negative with a positive
   * sum; values positive for harmonic and geometric means.
   */
  double
  weighted_mean(Averaging                  averaging,
                const std::vector<double> &weights,
                const std::vector<double> &values);

  /** Replace every value by the weighted mean (no change for `none`). */
  void
  average_in_place(Averaging                  averaging,
                   const std::vector<double> &weights,
                   std::vector<double>       &values);
} // namespace strata::Rheology

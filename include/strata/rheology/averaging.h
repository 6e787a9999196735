#pragma once

#include <deal.II/base/symmetric_tensor.h>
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

  /**
   * Average the law tau = 2 eta D + S of the points of one cell into one
   * law tau = 2 eta_K D + S_K for all of them, consistently (doc/rheology.md,
   * "Averaging a law with memory"):
   * - eta_K is the weighted mean of @p viscosity of the chosen kind;
   * - arithmetic (points in parallel, one strain rate): S_K = <S>;
   * - harmonic (points in series, one stress): the strain rates add,
   *   <D_q> = <(tau - S_q) / (2 eta_q)>, which gives S_K = eta_K <S / eta>;
   * - geometric has no such model; it takes S_K = eta_K <S / eta> as well,
   *   which, like both others, is exact when S / eta is the same at every
   *   point (one material, or one elastic strain rate).
   * Averaging only the viscosity and keeping each point's S mixes the two
   * models: the memory of a stiff point then acts on the strain rate of the
   * soft average, and the stored stress runs away.
   * @p memory may be empty (no viscoelastic material). No change for `none`.
   */
  template <int dim>
  void
  average_law_in_place(Averaging                                     averaging,
                       const std::vector<double>                    &weights,
                       std::vector<double>                          &viscosity,
                       std::vector<dealii::SymmetricTensor<2, dim>> &memory);
} // namespace strata::Rheology

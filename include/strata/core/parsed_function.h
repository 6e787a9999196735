#pragma once

#include <deal.II/base/function_parser.h>
#include <deal.II/base/point.h>
#include <memory>
#include <strata/core/prm_reader.h>
#include <string>
#include <utility>
#include <vector>

namespace strata::Core
{
  /**
   * A muparser function of x, y, (z,) and t with @p n_components components
   * separated by ';', checked by one evaluation at @p probe; errors name
   * @p path. Every failure of the parser (deal.II's ExcParseError, muparser's
   * own mu::ParserError, which deal.II lets through for invalid constant
   * names, or any other exception) and a ',' outside parentheses (muparser
   * would keep only the last of "a, b") become an InputError.
   */
  template <int dim>
  std::unique_ptr<dealii::FunctionParser<dim>>
  make_parsed_function(const std::string                                 &expression,
                       unsigned int                                       n_components,
                       const std::vector<std::pair<std::string, double>> &constants,
                       const PrmReader                                   &reader,
                       const std::string                                 &path,
                       const dealii::Point<dim>                          &probe);

  /**
   * Evaluate component 0 of @p f at t = 0 on a grid of 9 points per
   * direction over the box [@p lower, @p upper] (corners, face centres and
   * the centre among them) and throw an InputError naming @p path and the
   * first point where it is NaN or infinite. For conditions, whose NaN would
   * count as "nonzero" and claim the point.
   */
  template <int dim>
  void
  check_finite_over_box(const dealii::Function<dim> &f,
                        const std::string           &expression,
                        const dealii::Point<dim>    &lower,
                        const dealii::Point<dim>    &upper,
                        const PrmReader             &reader,
                        const std::string           &path);
} // namespace strata::Core

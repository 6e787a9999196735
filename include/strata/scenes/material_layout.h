#pragma once

#include <deal.II/base/function_parser.h>
#include <deal.II/base/point.h>
#include <memory>
#include <strata/core/parsed_function.h>
#include <strata/core/prm_reader.h>
#include <strata/rheology/material_parameters.h>
#include <vector>

namespace strata::Scenes
{
  /**
   * The initial material layout of a prm scene: regions given by muparser
   * conditions, evaluated in order, the last region that claims a point
   * deciding its material; unclaimed points get material 0. A region claims
   * the points where its condition is a nonzero number.
   */
  template <int dim>
  class MaterialLayout
  {
  public:
    /**
     * Parse and check the expressions; errors name 'Materials/Layout'. Each
     * condition is evaluated on a grid of points over the box [@p lower,
     * @p upper] (check_finite_over_box()): a condition that is NaN or
     * infinite there (e.g. '0/0', which would claim every point) is an
     * InputError.
     */
    MaterialLayout(const Rheology::MaterialParameters &parameters,
                   const Core::PrmReader              &reader,
                   const dealii::Point<dim>           &lower,
                   const dealii::Point<dim>           &upper);

    unsigned int
    material_at(const dealii::Point<dim> &p) const;

  private:
    std::vector<unsigned int>                                 material;
    std::vector<std::unique_ptr<dealii::FunctionParser<dim>>> condition;
  };

} // namespace strata::Scenes

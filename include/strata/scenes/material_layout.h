#pragma once

#include <strata/core/prm_reader.h>
#include <strata/rheology/material_parameters.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/point.h>

#include <memory>
#include <vector>

namespace strata::Scenes
{
  /**
   * The initial material layout of a prm scene: regions given by muparser
   * conditions, evaluated in order, the last region that claims a point
   * deciding its material; unclaimed points get material 0.
   */
  template <int dim>
  class MaterialLayout
  {
  public:
    /** Parse and check the expressions; errors name 'Materials/Layout'. */
    MaterialLayout(const Rheology::MaterialParameters &parameters,
                   const Core::PrmReader              &reader,
                   const dealii::Point<dim>           &probe);

    unsigned int
    material_at(const dealii::Point<dim> &p) const;

  private:
    std::vector<unsigned int>                                  material;
    std::vector<std::unique_ptr<dealii::FunctionParser<dim>>>  condition;
  };

  /**
   * A muparser function of x, y, (z,) and t with @p n_components components
   * separated by ';', checked by one evaluation at @p probe; errors name
   * @p path.
   */
  template <int dim>
  std::unique_ptr<dealii::FunctionParser<dim>>
  make_parsed_function(const std::string                             &expression,
                       unsigned int                                   n_components,
                       const std::vector<std::pair<std::string, double>> &constants,
                       const Core::PrmReader                         &reader,
                       const std::string                             &path,
                       const dealii::Point<dim>                      &probe);
} // namespace strata::Scenes

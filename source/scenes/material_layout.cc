#include <cmath>
#include <deal.II/base/exceptions.h>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/scenes/material_layout.h>

namespace strata::Scenes
{
  template <int dim>
  MaterialLayout<dim>::MaterialLayout(const Rheology::MaterialParameters &parameters,
                                      const Core::PrmReader              &reader,
                                      const dealii::Point<dim>           &lower,
                                      const dealii::Point<dim>           &upper)
  {
    const dealii::Point<dim> centre = 0.5 * (lower + upper);
    for (const auto &[m, text] : parameters.layout)
    {
      material.push_back(m);
      condition.push_back(Core::make_parsed_function<dim>(text,
                                                          1,
                                                          parameters.constants,
                                                          reader,
                                                          "Materials/Layout",
                                                          centre));
      Core::check_finite_over_box(*condition.back(),
                                  parameters.names[m] + ":" + text,
                                  lower,
                                  upper,
                                  reader,
                                  "Materials/Layout");
    }
  }

  template <int dim>
  unsigned int
  MaterialLayout<dim>::material_at(const dealii::Point<dim> &p) const
  {
    // NaN (possible only between the points Core::check_finite_over_box() saw)
    // claims nothing.
    for (std::size_t r = condition.size(); r-- > 0;)
      if (const double v = condition[r]->value(p); v != 0. && !std::isnan(v))
        return material[r];
    return 0;
  }

  template class MaterialLayout<2>;
  template class MaterialLayout<3>;
} // namespace strata::Scenes

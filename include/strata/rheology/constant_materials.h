#pragma once

#include <strata/rheology/material_model.h>

#include <vector>

namespace strata::Rheology
{
  /**
   * Each material has a constant density and viscosity (the table of the
   * prm's "Materials" subsection).
   */
  template <int dim>
  class ConstantMaterials : public MaterialModel<dim>
  {
  public:
    ConstantMaterials(std::vector<double> density, std::vector<double> viscosity);

    void
    evaluate(const MaterialInputs<dim> &in,
             MaterialOutputs<dim>      &out) const override;

  private:
    std::vector<double> density, viscosity;
  };
} // namespace strata::Rheology

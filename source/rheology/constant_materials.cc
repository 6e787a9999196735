#include <strata/rheology/constant_materials.h>

#include <deal.II/base/exceptions.h>

namespace strata::Rheology
{
  template <int dim>
  ConstantMaterials<dim>::ConstantMaterials(std::vector<double> density,
                                            std::vector<double> viscosity)
    : density(std::move(density))
    , viscosity(std::move(viscosity))
  {
    AssertDimension(this->density.size(), this->viscosity.size());
  }

  template <int dim>
  void
  ConstantMaterials<dim>::evaluate(const MaterialInputs<dim> &in,
                                   MaterialOutputs<dim>      &out) const
  {
    out.resize(in.size());
    for (unsigned int q = 0; q < in.size(); ++q)
      {
        const unsigned int m = in.material[q];
        AssertIndexRange(m, density.size());
        out.density[q]   = density[m];
        out.viscosity[q] = viscosity[m];
      }
  }

  template class ConstantMaterials<2>;
  template class ConstantMaterials<3>;
} // namespace strata::Rheology

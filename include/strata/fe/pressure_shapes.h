#pragma once

#include <deal.II/base/point.h>
#include <deal.II/fe/fe.h>
#include <utility>
#include <vector>

namespace strata::FE
{
  /**
   * Values of the discontinuous pressure of a Stokes FESystem (base element
   * 1, FE_DGP) at arbitrary reference points of a cell. FE_DGP is defined
   * on the reference cell, so no geometry is needed.
   */
  template <int dim>
  class PressureShapes
  {
  public:
    explicit PressureShapes(const dealii::FiniteElement<dim> &fe);

    void
    reinit(const std::vector<dealii::Point<dim>> &reference);

    /** p(x_q) from the cell's DoF values (all system DoFs of the cell). */
    double
    pressure(unsigned int q, const std::vector<double> &cell_values) const;

    /** The number of pressure DoFs of a cell. */
    unsigned int
    n_dofs() const
    {
      return dofs.size();
    }

    /** The cell's system DoF index of pressure DoF @p k. */
    unsigned int
    system_index(unsigned int k) const
    {
      return dofs[k].first;
    }

    /** Pressure shape function @p k at point @p q. */
    double
    value(unsigned int k, unsigned int q) const
    {
      return values[q * dofs.size() + k];
    }

  private:
    const dealii::FiniteElement<dim>                  &base;
    std::vector<std::pair<unsigned int, unsigned int>> dofs; // system, base
    std::vector<double>                                values;
  };
} // namespace strata::FE

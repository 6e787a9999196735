#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/fe/fe.h>
#include <deal.II/grid/tria.h>
#include <vector>

namespace strata::FE
{
  /**
   * Values and physical gradients of the velocity shape functions of a
   * Stokes FESystem (velocity: dim copies of FE_Q(k)) at arbitrary reference
   * points of one cell, with the bilinear (trilinear) geometry of the cell.
   *
   * This is what the element integrals at particles need: the points differ
   * from cell to cell, so a FEValues object would have to be rebuilt for
   * every cell. Here the tensor-product structure is used directly: 1D
   * Lagrange values on the FE_Q support points, multiplied per direction
   * (doc/architecture.md has the measured cost of both).
   */
  template <int dim>
  class VelocityShapes
  {
  public:
    /** One velocity DoF of the cell: phi = psi_scalar e_component. */
    struct Dof
    {
      unsigned int system_index;
      unsigned int component;
      unsigned int scalar;
    };

    explicit VelocityShapes(const dealii::FiniteElement<dim> &fe);

    /** Evaluate at @p reference points (unit-cell coordinates) of @p cell. */
    void
    reinit(const typename dealii::Triangulation<dim>::cell_iterator &cell,
           const std::vector<dealii::Point<dim>>                    &reference);

    unsigned int
    n_points() const
    {
      return n_q;
    }

    /** Number of scalar shape functions, (k+1)^dim. */
    unsigned int
    n_scalar() const
    {
      return n_s;
    }

    const std::vector<Dof> &
    dofs() const
    {
      return velocity_dofs;
    }

    double
    value(const unsigned int scalar, const unsigned int q) const
    {
      return values[q * n_s + scalar];
    }

    /** Gradient in physical coordinates. */
    const dealii::Tensor<1, dim> &
    gradient(const unsigned int scalar, const unsigned int q) const
    {
      return gradients[q * n_s + scalar];
    }

    /** det J of the cell's geometry at point q. */
    double
    jacobian_determinant(const unsigned int q) const
    {
      return det_J[q];
    }

    /** Physical position of point q. */
    const dealii::Point<dim> &
    position(const unsigned int q) const
    {
      return positions[q];
    }

    /** grad u (x_q): entry [i][j] = d u_i / d x_j. */
    dealii::Tensor<2, dim>
    velocity_gradient(unsigned int q, const std::vector<double> &cell_values) const;

  private:
    unsigned int                               degree;
    unsigned int                               n_s = 0, n_q = 0;
    std::vector<double>                        nodes; // 1D support points
    std::vector<std::array<unsigned int, dim>> index; // scalar -> 1D indices
    std::vector<Dof>                           velocity_dofs;
    std::vector<double>                        values;
    std::vector<dealii::Tensor<1, dim>>        gradients;
    std::vector<double>                        det_J;
    std::vector<dealii::Point<dim>>            positions;
  };
} // namespace strata::FE

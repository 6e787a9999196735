#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/grid/tria.h>
#include <vector>

namespace strata::FE
{
  /**
   * The integration points of one cell: where the element integrals of the
   * viscous block and the body force are evaluated, with their weights and
   * the material that each point carries.
   *
   * Weights are physical (they already contain the Jacobian determinant), so
   * that a weight scheme can integrate polynomials of the physical
   * coordinates exactly on distorted cells.
   */
  template <int dim>
  struct CellIntegrationPoints
  {
    /** Coordinates in the unit cell [0,1]^dim. */
    std::vector<dealii::Point<dim>> reference;
    /** Physical coordinates. */
    std::vector<dealii::Point<dim>> position;
    /** Physical weights: sum_q JxW[q] f(x_q) approximates int_K f dx. */
    std::vector<double> JxW;
    /** Material index of each point (into the scene's material list). */
    std::vector<unsigned int> material;
    /**
     * The properties (history) carried by each point: the particle's
     * property array, or nullptr for points without history (Gauss points
     * of the layout). Their meaning is given by the swarm's property layout.
     */
    std::vector<const double *> properties;
    /**
     * Total degree of the per-cell polynomial fit of the points'
     * coefficients that is integrated at Gauss points, the points
     * integrating what it misses (0: none; doc/method.md section 3.6).
     * Particles only: Gauss points have nothing to add.
     */
    unsigned int reconstruction_degree = 0;

    unsigned int
    size() const
    {
      return static_cast<unsigned int>(JxW.size());
    }

    void
    resize(const unsigned int n)
    {
      reference.resize(n);
      position.resize(n);
      JxW.resize(n);
      material.resize(n);
      properties.assign(n, nullptr);
      reconstruction_degree = 0;
    }
  };

  /**
   * Where the integration points of each cell come from: Gauss points with
   * the material of the initial layout, or the Lagrangian particles of the
   * cell with fitted weights. The Stokes assembly sees only this interface.
   */
  template <int dim>
  class IntegrationPointSource
  {
  public:
    virtual ~IntegrationPointSource() = default;

    /** Fill @p points for a locally owned active cell. */
    virtual void
    fill(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
         CellIntegrationPoints<dim>                                      &points) const = 0;
  };
} // namespace strata::FE

#pragma once

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <functional>
#include <strata/fe/gauss_points.h>
#include <strata/fe/integration_points.h>
#include <strata/swarm/particle_set.h>
#include <strata/swarm/weight_fitting.h>
#include <vector>

namespace strata::Swarm
{
  /**
   * Integration points from particles (doc/method.md section 3; the
   * paper's eq. 13 and 18): in each cell, the particles of the cell with
   * weights from the chosen scheme, or (scheme `gauss`) Gauss points
   * carrying the material of the nearest particle of the cell.
   *
   * A cell without particles should not occur (population control fills
   * cells); if one does, it is integrated with Gauss points and the initial
   * material layout, and the cell is reported (fallback_cells()).
   */
  template <int dim>
  class ParticlePoints : public FE::IntegrationPointSource<dim>
  {
  public:
    ParticlePoints(ParticleSet<dim>                                       &swarm,
                   WeightScheme                                            scheme,
                   unsigned int                                            n_gauss_1d,
                   std::function<unsigned int(const dealii::Point<dim> &)> layout);

    void
    fill(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
         FE::CellIntegrationPoints<dim>                                  &points) const override;

    /**
     * Whether the particles now in @p cell meet the scheme's moment
     * constraints with w >= 0 (always true for fixed, constant and gauss
     * weights when the cell has particles). When they do, the weights are
     * kept on the particles and reused by fill() until
     * particles_changed().
     */
    bool
    weights_feasible(const typename dealii::Triangulation<dim>::active_cell_iterator &cell) const;

    /** Forget the kept weights (after particles moved). */
    void
    particles_changed();

    /** Forget cached cell moments and weights (after the mesh changed). */
    void
    geometry_changed();

    /** Cells whose moments could not be met with w >= 0 since reset(). */
    unsigned long
    n_inexact_cells() const
    {
      return inexact;
    }

    /** Wall seconds spent fitting weights since reset(), this rank. */
    double
    fit_seconds() const
    {
      return fitting_time;
    }

    /** Centres of cells that had no particles since reset(). */
    const std::vector<dealii::Point<dim>> &
    fallback_cells() const
    {
      return fallback_centres;
    }

    void
    reset_counters();

  private:
    /** Reference weights and local coordinates of the cell's particles into
     * w0 and local; returns the sum of the reference weights. */
    double
    collect(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
            FE::CellIntegrationPoints<dim>                                  *points) const;

    /** int_K m_k((x - c)/h) dx / |K| for the scheme's monomials. */
    const std::vector<double> &
    cell_moments(const typename dealii::Triangulation<dim>::active_cell_iterator &cell) const;

    ParticleSet<dim>                                &swarm;
    const WeightScheme                               scheme;
    const std::vector<std::array<unsigned int, dim>> exponents;
    FE::GaussPoints<dim>                             gauss;
    const dealii::QGauss<dim>                        moment_quadrature;
    const dealii::FE_Q<dim>                          geometry_fe;
    mutable std::unique_ptr<dealii::FEValues<dim>>   geometry;
    mutable std::vector<std::vector<double>>         moments;
    /** Per active cell: the particles' weight slots hold valid weights. */
    mutable std::vector<unsigned char>      fresh;
    mutable unsigned long                   inexact      = 0;
    mutable double                          fitting_time = 0;
    mutable std::vector<dealii::Point<dim>> fallback_centres;
    // Scratch.
    mutable std::vector<dealii::Point<dim>>                                                  local;
    mutable std::vector<double>                                                              w0, w;
    mutable std::vector<typename dealii::Particles::ParticleHandler<dim>::particle_iterator> order;
  };
} // namespace strata::Swarm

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
    /** With @p mixed_scheme, cells whose particles carry more than one
     * material fit that scheme's moments instead of @p scheme's (the
     * coefficient reconstruction, doc/method.md section 3.6). */
    ParticlePoints(ParticleSet<dim>                                       &swarm,
                   WeightScheme                                            scheme,
                   unsigned int                                            n_gauss_1d,
                   std::function<unsigned int(const dealii::Point<dim> &)> layout,
                   WeightScheme                                            mixed_scheme);

    /**
     * The particles of @p cell in the order of their positions (so that
     * the sums of the assembly do not depend on how the particles are
     * stored, which differs with the number of ranks), with the weights
     * that fit_all() stored on them. Reads only: a cell that has particles
     * but no current weights is an internal error.
     */
    void
    fill(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
         FE::CellIntegrationPoints<dim>                                  &points) const override;

    /**
     * Fit the weights of every locally owned cell whose particles or
     * geometry changed since its last fit, and store them on the particles
     * (for fill() and for output); with fixed and constant weights, store
     * those. Counts the cells whose moments could not be met with w >= 0 and
     * records the cells without particles (these are integrated with Gauss
     * points). Call it before an assembly; it is cheap when nothing changed.
     */
    void
    fit_all();

    /**
     * Whether the particles now in @p cell meet the scheme's moment
     * constraints with w >= 0 (always true for fixed, constant and gauss
     * weights when the cell has particles). When they do, the weights are
     * kept on the particles and fit_all() does not fit the cell again
     * until particles_changed().
     */
    bool
    weights_feasible(const typename dealii::Triangulation<dim>::active_cell_iterator &cell);

    /** Forget the kept weights (after particles moved). */
    void
    particles_changed();

    /** Forget cached cell moments and weights (after the mesh changed). */
    void
    geometry_changed();

    /** Cells of this rank whose moments could not be met with w >= 0, at
     * the last fit_all(). */
    unsigned long
    n_inexact_cells() const
    {
      return inexact;
    }

    /** Wall seconds spent fitting weights since reset_counters(), this rank. */
    double
    fit_seconds() const
    {
      return fitting_time;
    }

    /** Centres of the cells of this rank without particles, at the last
     * fit_all(). */
    const std::vector<dealii::Point<dim>> &
    fallback_cells() const
    {
      return fallback_centres;
    }

    /** Restart the fitting time. */
    void
    reset_counters();

  private:
    /** The particles of @p cell sorted by position into order, with their
     * local coordinates (x - c) / h into local and reference weights into
     * w0; returns the sum of the reference weights. */
    double
    collect(const typename dealii::Triangulation<dim>::active_cell_iterator &cell);

    /** int_K m_k((x - c)/h) dx / |K| for the basis functions of moment
     * set @p set (0: the scheme's, 1: that of mixed cells). */
    const std::vector<double> &
    cell_moments(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
                 unsigned int                                                     set);

    /** The moment set of @p cell: 1 if its particles carry more than one
     * material and mixed cells have their own set, else 0. */
    unsigned int
    moment_set(const typename dealii::Triangulation<dim>::active_cell_iterator &cell) const;

    /** Store @p weights (physical) on the particles of order. */
    void
    store_weights(const std::vector<double> &weights, double scale);

    /** What fit_all() knows of a cell's weights. */
    enum class Fit : unsigned char
    {
      stale,
      exact,
      inexact
    };

    ParticleSet<dim>  &swarm;
    const WeightScheme scheme;
    /** The exponents of the scheme's moments, and of the mixed cells'. */
    const std::array<std::vector<std::array<unsigned int, dim>>, 2> exponents;
    FE::GaussPoints<dim>                                            gauss;
    const dealii::QGauss<dim>                                       moment_quadrature;
    const dealii::FE_Q<dim>                                         geometry_fe;
    std::unique_ptr<dealii::FEValues<dim>>                          geometry;
    /** Per moment set and active cell, the cached moments. */
    std::array<std::vector<std::vector<double>>, 2> moments;
    /** Per active cell: whether the particles' weight slots hold current
     * weights, and whether they meet the moments. */
    std::vector<Fit>                fits;
    unsigned long                   inexact      = 0;
    double                          fitting_time = 0;
    std::vector<dealii::Point<dim>> fallback_centres;
    // Scratch of the fitting.
    std::vector<dealii::Point<dim>> local;
    std::vector<double>             w0, w;
    std::vector<std::pair<dealii::Point<dim>,
                          typename dealii::Particles::ParticleHandler<dim>::particle_iterator>>
      order;
  };
} // namespace strata::Swarm

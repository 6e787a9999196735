#pragma once

#include <deal.II/base/point.h>
#include <strata/fe/cell_polynomial_fit.h>
#include <vector>

namespace strata::Stokes
{
  /**
   * The split of a cell's integrands into a smooth part, integrated at
   * Gauss points, and the rest, integrated at the particles with their
   * weights (`Particles/Coefficient reconstruction`, doc/method.md section
   * 3.6). For a coefficient c known at the particles, with its
   * least-squares polynomial fit c~ on the cell,
   *
   *   int_K c f  ~  sum_g W_g c~(x_g) f(x_g) + sum_p w_p (c_p - c~(x_p)) f(x_p).
   *
   * Where c is smooth, c - c~ is of the order h^(degree + 1), so that the
   * particles' weights need only be positive and exact on the volume for
   * the element's rate; where c is a polynomial of the fit's degree (a
   * constant density, an averaged viscosity), the Gauss points integrate
   * it exactly. The viscosity is fitted by its logarithm (a positive fit);
   * where that misses some particle's viscosity by more than 10%, the cell
   * is integrated by the particles alone, which keeps the viscous block
   * positive definite at material interfaces.
   *
   * Pure arithmetic on the points of one cell: unit-tested without a mesh.
   */
  template <int dim>
  class CoefficientSplit
  {
  public:
    /** The largest relative miss of the viscosity fit at a particle for
     * which the viscous block is split. */
    static constexpr double viscosity_tolerance = 0.1;

    /**
     * Set up for the cell's particles at @p points and its Gauss points
     * @p gauss_points (physical coordinates), the fit of total degree
     * @p degree in the local coordinates (x - @p centre) / @p scale. False
     * if the particles do not determine the fit well
     * (FE::CellPolynomialFit::reinit): then nothing is split.
     */
    bool
    reinit(const std::vector<dealii::Point<dim>> &points,
           const std::vector<dealii::Point<dim>> &gauss_points,
           const dealii::Point<dim>              &centre,
           double                                 scale,
           unsigned int                           degree);

    /**
     * The viscous block's coefficients: @p point_coefficient[p] =
     * w_p (eta_p - eta~(x_p)) and @p gauss_coefficient[g] = W_g eta~(x_g),
     * true; or, where the fit misses (or reinit() failed), w_p eta_p and
     * nothing at the Gauss points, false.
     */
    bool
    split_viscosity(const std::vector<double> &eta,
                    const std::vector<double> &point_weights,
                    const std::vector<double> &gauss_weights,
                    std::vector<double>       &point_coefficient,
                    std::vector<double>       &gauss_coefficient);

    /**
     * Fields of @p n_components components per point (point_values[p * n +
     * c]): the fit of each component at the Gauss points into
     * @p gauss_values (same layout), and @p point_values replaced by what
     * the fit misses there. Needs a successful reinit().
     */
    void
    split_field(unsigned int         n_components,
                std::vector<double> &point_values,
                std::vector<double> &gauss_values);

  private:
    FE::CellPolynomialFit<dim>      fit;
    std::vector<dealii::Point<dim>> gauss_points;
    std::vector<double>             values, coefficients;
    bool                            ready = false;
  };
} // namespace strata::Stokes

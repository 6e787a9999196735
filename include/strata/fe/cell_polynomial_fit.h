#pragma once

#include <deal.II/base/point.h>
#include <vector>

namespace strata::FE
{
  /**
   * Least-squares fits of point values by one polynomial of total degree
   * at most 1 or 2 on a cell, in the cell's local coordinates
   * xi = (x - centre) / scale: the smooth part of a coefficient that the
   * particles carry (doc/method.md section 3.6).
   *
   * reinit() factors the normal equations of the points once; fit() then
   * costs one pair of triangular solves per field, value() one polynomial
   * evaluation. No allocation once the largest cell has been seen.
   */
  template <int dim>
  class CellPolynomialFit
  {
  public:
    /** Number of coefficients of total degree @p degree: 1, dim + 1 or
     * (dim + 1)(dim + 2) / 2. */
    static unsigned int
    n_coefficients(unsigned int degree);

    /**
     * Set up the fit of values at @p points (physical coordinates) by a
     * polynomial of total degree @p degree (1 or 2). False if the points
     * do not determine it well: fewer than twice as many points as
     * coefficients, or normal equations whose smallest Cholesky pivot is
     * below 1e-6 of the largest diagonal entry (points on one line, or
     * all in one corner of the cell).
     */
    bool
    reinit(const std::vector<dealii::Point<dim>> &points,
           const dealii::Point<dim>              &centre,
           double                                 scale,
           unsigned int                           degree);

    /** The coefficients of the least-squares fit of @p values (one per
     * point of reinit()) into @p coefficients. */
    void
    fit(const std::vector<double> &values, std::vector<double> &coefficients) const;

    /** The fitted polynomial at the physical point @p x. */
    double
    value(const std::vector<double> &coefficients, const dealii::Point<dim> &x) const;

    /** The fitted polynomial at the i-th point of reinit(). */
    double
    value_at_point(const std::vector<double> &coefficients, unsigned int i) const;

  private:
    /** The basis (1, xi_d, xi_d xi_e) at @p xi into @p out. */
    void
    basis(const dealii::Point<dim> &xi, double *out) const;

    unsigned int                degree = 0, n_c = 0, n_p = 0;
    dealii::Point<dim>          centre;
    double                      scale = 1;
    std::vector<double>         V;      // n_p x n_c basis values, by points
    std::vector<double>         factor; // Cholesky factor of V^T V (lower, row-major)
    mutable std::vector<double> work;
  };
} // namespace strata::FE

// The coefficient split of Particles/Coefficient reconstruction
// (doc/method.md section 3.6): the least-squares fit reproduces polynomials
// of its degree, the split of a smooth coefficient leaves only a residual of
// the order h^(degree + 1) to the particles, a material interface turns the
// viscosity's split off, and degenerate point sets are refused.

#include "check.h"

#include <cmath>
#include <random>
#include <strata/fe/cell_polynomial_fit.h>
#include <strata/stokes/coefficient_split.h>

using namespace strata;
using namespace strata::test;

namespace
{
  template <int dim>
  std::vector<dealii::Point<dim>>
  random_points(const unsigned int n, const dealii::Point<dim> &centre, const double h)
  {
    std::mt19937                           generator(7);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    std::vector<dealii::Point<dim>>        points(n);
    for (auto &p : points)
      for (unsigned int d = 0; d < dim; ++d)
        p[d] = centre[d] + h * u(generator);
    return points;
  }

  /** The 2x2(x2) Gauss points of the square (cube) of side h at centre. */
  template <int dim>
  std::vector<dealii::Point<dim>>
  gauss_points(const dealii::Point<dim> &centre, const double h)
  {
    const double                    a = h / (2 * std::sqrt(3.));
    std::vector<dealii::Point<dim>> out;
    for (unsigned int i = 0; i < (1u << dim); ++i)
    {
      dealii::Point<dim> p = centre;
      for (unsigned int d = 0; d < dim; ++d)
        p[d] += (i >> d & 1) ? a : -a;
      out.push_back(p);
    }
    return out;
  }

  template <int dim>
  void
  reproduces_polynomials()
  {
    const std::string        D = std::to_string(dim) + "D: ";
    const dealii::Point<dim> centre =
      dim == 2 ? dealii::Point<dim>(0.3, 0.7) : dealii::Point<dim>();
    const double               h      = 0.05;
    const auto                 points = random_points<dim>(20, centre, h);
    FE::CellPolynomialFit<dim> fit;
    check_true(D + "20 random points determine a quadratic fit",
               fit.reinit(points, centre, h / 2, 2));
    check_true(D + "6 (10) coefficients of total degree 2",
               FE::CellPolynomialFit<dim>::n_coefficients(2) == (dim == 2 ? 6u : 10u));
    // f = 1 + 3x - 2y + 5xy + 7y^2 (+ z^2 in 3D): reproduced to round-off.
    const auto f = [](const dealii::Point<dim> &x)
    {
      double v = 1 + 3 * x[0] - 2 * x[1] + 5 * x[0] * x[1] + 7 * x[1] * x[1];
      if (dim == 3)
        v += x[2] * x[2] - 4 * x[0] * x[2];
      return v;
    };
    std::vector<double> values, coefficients;
    for (const auto &p : points)
      values.push_back(f(p));
    fit.fit(values, coefficients);
    double worst = 0;
    for (unsigned int i = 0; i < points.size(); ++i)
      worst = std::max(worst, std::abs(fit.value_at_point(coefficients, i) - values[i]));
    const dealii::Point<dim> elsewhere = centre + dealii::Point<dim>::unit_vector(0) * 0.01;
    worst = std::max(worst, std::abs(fit.value(coefficients, elsewhere) - f(elsewhere)));
    check_near(D + "quadratic fit of a quadratic: largest error", worst, 0, 1e-12);

    // Too few points (fewer than coefficients + 2), and points on one line.
    check_true(D + "7 (11) points refused for a quadratic fit",
               !fit.reinit(random_points<dim>(dim == 2 ? 7 : 11, centre, h), centre, h / 2, 2));
    std::vector<dealii::Point<dim>> line;
    for (unsigned int i = 0; i < 20; ++i)
      line.push_back(centre + dealii::Point<dim>::unit_vector(0) * (h * (i / 19. - 0.5)));
    check_true(D + "points on one line refused", !fit.reinit(line, centre, h / 2, 1));
  }

  template <int dim>
  void
  splits_smooth_and_sharp()
  {
    const std::string         D      = std::to_string(dim) + "D: ";
    const dealii::Point<dim>  centre = dealii::Point<dim>::unit_vector(0) * 0.5;
    const std::vector<double> gauss_weights(1u << dim, 1.);
    // A smooth viscosity exp(sin(3 x) + y^2 (+ z)): on cells of side h the
    // particles keep a residual of order h^3 of eta (quadratic fit of
    // log eta, which is not quadratic).
    double previous = 0;
    for (const double h : {0.1, 0.05, 0.025})
    {
      const auto          points = random_points<dim>(dim == 2 ? 9 : 27, centre, h);
      std::vector<double> eta, w(points.size(), std::pow(h, dim) / points.size());
      for (const auto &p : points)
        eta.push_back(std::exp(std::sin(3 * p[0]) + p[1] * p[1] + (dim == 3 ? p[2] : 0.)));
      Stokes::CoefficientSplit<dim> split;
      check_true(D + "split set up, h = " + std::to_string(h),
                 split.reinit(points, gauss_points<dim>(centre, h), centre, h / 2, 2));
      std::vector<double> point_coefficient, gauss_coefficient;
      const bool          smooth =
        split.split_viscosity(eta, w, gauss_weights, point_coefficient, gauss_coefficient);
      check_true(D + "smooth viscosity split, h = " + std::to_string(h), smooth);
      double residual = 0;
      for (unsigned int p = 0; p < points.size(); ++p)
        residual = std::max(residual, std::abs(point_coefficient[p] / w[p]) / eta[p]);
      if (previous > 0)
        check_near(D + "log2 of the residual's decrease at h = " + std::to_string(h),
                   std::log2(previous / residual),
                   3,
                   0.6);
      previous = residual;
      // Gauss points carry the fit: about eta there.
      const auto gp = gauss_points<dim>(centre, h);
      check_relative(D + "fitted viscosity at a Gauss point, h = " + std::to_string(h),
                     gauss_coefficient[0],
                     std::exp(std::sin(3 * gp[0][0]) + gp[0][1] * gp[0][1] +
                              (dim == 3 ? gp[0][2] : 0.)),
                     1e-4);
    }

    // A viscosity jump of 1e3 inside the cell: not split, the particles
    // carry w eta alone.
    const double        h      = 0.1;
    const auto          points = random_points<dim>(dim == 2 ? 16 : 27, centre, h);
    std::vector<double> eta, w(points.size(), 1.);
    for (const auto &p : points)
      eta.push_back(p[0] < centre[0] ? 1e3 : 1.);
    Stokes::CoefficientSplit<dim> split;
    split.reinit(points, gauss_points<dim>(centre, h), centre, h / 2, 2);
    std::vector<double> point_coefficient, gauss_coefficient;
    check_true(D + "viscosity jump inside the cell: not split",
               !split.split_viscosity(eta, w, gauss_weights, point_coefficient, gauss_coefficient));
    bool whole = gauss_coefficient.empty();
    for (unsigned int p = 0; p < points.size(); ++p)
      whole = whole && point_coefficient[p] == eta[p];
    check_true(D + "unsplit: w eta at the particles, nothing at Gauss points", whole);

    // A field: a density jump is split all the same (linear in the data):
    // the Gauss values plus the particles' residuals integrate what the
    // particles integrate, up to the Gauss rule's error on the fit.
    std::vector<double> field, gauss_field;
    for (const auto &p : points)
    {
      field.push_back(p[0] < centre[0] ? 2. : 1.);
      field.push_back(3.);
    }
    split.split_field(2, field, gauss_field);
    double constant_residual = 0;
    for (unsigned int p = 0; p < points.size(); ++p)
      constant_residual = std::max(constant_residual, std::abs(field[2 * p + 1]));
    check_near(D + "constant component: nothing left to the particles",
               constant_residual,
               0,
               1e-12);
    check_near(D + "constant component at a Gauss point", gauss_field[1], 3, 1e-12);
  }
} // namespace

int
main()
{
  reproduces_polynomials<2>();
  reproduces_polynomials<3>();
  splits_smooth_and_sharp<2>();
  splits_smooth_and_sharp<3>();
  return failures;
}

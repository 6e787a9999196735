#include <cmath>
#include <deal.II/base/exceptions.h>
#include <strata/core/dense_solve.h>
#include <strata/fe/cell_polynomial_fit.h>

namespace strata::FE
{
  template <int dim>
  unsigned int
  CellPolynomialFit<dim>::n_coefficients(const unsigned int degree)
  {
    return degree == 0 ? 1 : degree == 1 ? dim + 1 : (dim + 1) * (dim + 2) / 2;
  }

  template <int dim>
  void
  CellPolynomialFit<dim>::basis(const dealii::Point<dim> &xi, double *out) const
  {
    unsigned int k = 0;
    out[k++]       = 1;
    if (degree >= 1)
      for (unsigned int d = 0; d < dim; ++d)
        out[k++] = xi[d];
    if (degree >= 2)
      for (unsigned int d = 0; d < dim; ++d)
        for (unsigned int e = d; e < dim; ++e)
          out[k++] = xi[d] * xi[e];
  }

  template <int dim>
  bool
  CellPolynomialFit<dim>::reinit(const std::vector<dealii::Point<dim>> &points,
                                 const dealii::Point<dim>              &centre_in,
                                 const double                           scale_in,
                                 const unsigned int                     degree_in)
  {
    Assert(degree_in >= 1 && degree_in <= 2, dealii::ExcIndexRange(degree_in, 1, 3));
    degree = degree_in;
    centre = centre_in;
    scale  = scale_in;
    n_c    = n_coefficients(degree);
    n_p    = points.size();
    if (n_p < n_c + 2)
      return false;
    V.resize(n_p * n_c);
    for (unsigned int p = 0; p < n_p; ++p)
      basis(dealii::Point<dim>((points[p] - centre) / scale), &V[p * n_c]);
    // Normal equations V^T V, lower triangle, then their Cholesky factor.
    factor.assign(n_c * n_c, 0.);
    for (unsigned int p = 0; p < n_p; ++p)
    {
      const double *v = &V[p * n_c];
      for (unsigned int i = 0; i < n_c; ++i)
        for (unsigned int j = 0; j <= i; ++j)
          factor[i * n_c + j] += v[i] * v[j];
    }
    return Core::cholesky_factor(factor, n_c, 1e-6);
  }

  template <int dim>
  void
  CellPolynomialFit<dim>::fit(const std::vector<double> &values,
                              std::vector<double>       &coefficients) const
  {
    AssertDimension(values.size(), n_p);
    coefficients.assign(n_c, 0.);
    for (unsigned int p = 0; p < n_p; ++p)
      for (unsigned int i = 0; i < n_c; ++i)
        coefficients[i] += V[p * n_c + i] * values[p];
    Core::cholesky_substitute(factor, coefficients.data(), n_c);
  }

  template <int dim>
  double
  CellPolynomialFit<dim>::value(const std::vector<double> &coefficients,
                                const dealii::Point<dim>  &x) const
  {
    work.resize(n_c);
    basis(dealii::Point<dim>((x - centre) / scale), work.data());
    double v = 0;
    for (unsigned int i = 0; i < n_c; ++i)
      v += coefficients[i] * work[i];
    return v;
  }

  template <int dim>
  double
  CellPolynomialFit<dim>::value_at_point(const std::vector<double> &coefficients,
                                         const unsigned int         i) const
  {
    const double *v   = &V[i * n_c];
    double        sum = 0;
    for (unsigned int k = 0; k < n_c; ++k)
      sum += coefficients[k] * v[k];
    return sum;
  }

  template class CellPolynomialFit<2>;
  template class CellPolynomialFit<3>;
} // namespace strata::FE

#include <cmath>
#include <deal.II/base/exceptions.h>
#include <strata/stokes/coefficient_split.h>

namespace strata::Stokes
{
  template <int dim>
  bool
  CoefficientSplit<dim>::reinit(const std::vector<dealii::Point<dim>> &points,
                                const std::vector<dealii::Point<dim>> &gauss_points_in,
                                const dealii::Point<dim>              &centre,
                                const double                           scale,
                                const unsigned int                     degree)
  {
    gauss_points = gauss_points_in;
    ready        = fit.reinit(points, centre, scale, degree);
    return ready;
  }

  template <int dim>
  bool
  CoefficientSplit<dim>::split_viscosity(const std::vector<double> &eta,
                                         const std::vector<double> &point_weights,
                                         const std::vector<double> &gauss_weights,
                                         std::vector<double>       &point_coefficient,
                                         std::vector<double>       &gauss_coefficient)
  {
    const unsigned int n = eta.size();
    AssertDimension(point_weights.size(), n);
    point_coefficient.resize(n);
    gauss_coefficient.clear();
    bool split = ready;
    if (split)
    {
      values.resize(n);
      for (unsigned int p = 0; p < n; ++p)
        values[p] = std::log(eta[p]);
      fit.fit(values, coefficients);
      for (unsigned int p = 0; p < n && split; ++p)
      {
        const double fitted  = std::exp(fit.value_at_point(coefficients, p));
        point_coefficient[p] = point_weights[p] * (eta[p] - fitted);
        split                = std::abs(eta[p] - fitted) <= viscosity_tolerance * fitted;
      }
    }
    if (!split)
    {
      for (unsigned int p = 0; p < n; ++p)
        point_coefficient[p] = point_weights[p] * eta[p];
      return false;
    }
    AssertDimension(gauss_weights.size(), gauss_points.size());
    gauss_coefficient.resize(gauss_points.size());
    for (unsigned int g = 0; g < gauss_points.size(); ++g)
      gauss_coefficient[g] = gauss_weights[g] * std::exp(fit.value(coefficients, gauss_points[g]));
    return true;
  }

  template <int dim>
  void
  CoefficientSplit<dim>::split_field(const unsigned int   n_components,
                                     std::vector<double> &point_values,
                                     std::vector<double> &gauss_values)
  {
    Assert(ready, dealii::ExcMessage("CoefficientSplit::split_field() without a fit"));
    const unsigned int n = point_values.size() / n_components;
    gauss_values.assign(gauss_points.size() * n_components, 0.);
    values.resize(n);
    for (unsigned int c = 0; c < n_components; ++c)
    {
      for (unsigned int p = 0; p < n; ++p)
        values[p] = point_values[p * n_components + c];
      fit.fit(values, coefficients);
      for (unsigned int p = 0; p < n; ++p)
        point_values[p * n_components + c] -= fit.value_at_point(coefficients, p);
      for (unsigned int g = 0; g < gauss_points.size(); ++g)
        gauss_values[g * n_components + c] = fit.value(coefficients, gauss_points[g]);
    }
  }

  template class CoefficientSplit<2>;
  template class CoefficientSplit<3>;
} // namespace strata::Stokes

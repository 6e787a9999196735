#include <cmath>
#include <strata/scenes/manufactured_solution.h>

namespace strata::Scenes
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;
  }

  template <int dim>
  ManufacturedSolution<dim>::ManufacturedSolution(const double viscosity_contrast)
      : a(std::log(viscosity_contrast))
  {
  }

  template <int dim>
  dealii::Tensor<1, dim>
  ManufacturedSolution<dim>::velocity(const dealii::Point<dim> &p) const
  {
    dealii::Tensor<1, dim> u;
    double                 s[dim], c[dim];
    for (unsigned int d = 0; d < dim; ++d)
    {
      s[d] = std::sin(pi * p[d]);
      c[d] = std::cos(pi * p[d]);
    }
    if constexpr (dim == 2)
    {
      u[0] = s[0] * c[1];
      u[1] = -c[0] * s[1];
    }
    else
    {
      u[0] = s[0] * c[1] * c[2];
      u[1] = c[0] * s[1] * c[2];
      u[2] = -2. * c[0] * c[1] * s[2];
    }
    return u;
  }

  template <int dim>
  dealii::Tensor<2, dim>
  ManufacturedSolution<dim>::velocity_gradient(const dealii::Point<dim> &p) const
  {
    dealii::Tensor<2, dim> g;
    double                 s[dim], c[dim];
    for (unsigned int d = 0; d < dim; ++d)
    {
      s[d] = std::sin(pi * p[d]);
      c[d] = std::cos(pi * p[d]);
    }
    if constexpr (dim == 2)
    {
      g[0][0] = pi * c[0] * c[1];
      g[0][1] = -pi * s[0] * s[1];
      g[1][0] = pi * s[0] * s[1];
      g[1][1] = -pi * c[0] * c[1];
    }
    else
    {
      g[0][0] = pi * c[0] * c[1] * c[2];
      g[0][1] = -pi * s[0] * s[1] * c[2];
      g[0][2] = -pi * s[0] * c[1] * s[2];
      g[1][0] = -pi * s[0] * s[1] * c[2];
      g[1][1] = pi * c[0] * c[1] * c[2];
      g[1][2] = -pi * c[0] * s[1] * s[2];
      g[2][0] = 2. * pi * s[0] * c[1] * s[2];
      g[2][1] = 2. * pi * c[0] * s[1] * s[2];
      g[2][2] = -2. * pi * c[0] * c[1] * c[2];
    }
    return g;
  }

  template <int dim>
  double
  ManufacturedSolution<dim>::pressure(const dealii::Point<dim> &p) const
  {
    double v = 1;
    for (unsigned int d = 0; d < dim; ++d)
      v *= std::cos(pi * p[d]);
    return v;
  }

  template <int dim>
  double
  ManufacturedSolution<dim>::viscosity(const dealii::Point<dim> &p) const
  {
    double sum = 0;
    for (unsigned int d = 0; d < dim; ++d)
      sum += p[d];
    return std::exp(a * sum / dim);
  }

  template <int dim>
  dealii::Tensor<1, dim>
  ManufacturedSolution<dim>::body_force(const dealii::Point<dim> &p) const
  {
    const double           eta = viscosity(p);
    const auto             g   = velocity_gradient(p);
    dealii::Tensor<1, dim> grad_eta, grad_p, f;
    for (unsigned int d = 0; d < dim; ++d)
    {
      grad_eta[d] = eta * a / dim;
      double v    = -pi * std::sin(pi * p[d]);
      for (unsigned int e = 0; e < dim; ++e)
        if (e != d)
          v *= std::cos(pi * p[e]);
      grad_p[d] = v;
    }
    f = dim * pi * pi * eta * velocity(p) + grad_p;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        f[i] -= (g[i][j] + g[j][i]) * grad_eta[j];
    return f;
  }

  template class ManufacturedSolution<2>;
  template class ManufacturedSolution<3>;
} // namespace strata::Scenes

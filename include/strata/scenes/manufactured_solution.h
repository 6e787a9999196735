#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

namespace strata::Scenes
{
  /**
   * A manufactured Stokes solution in the unit square or cube with free slip
   * on every face and a smooth variable viscosity (doc/benchmarks/
   * manufactured.md):
   *   2D: u = (sin(pi x) cos(pi y), -cos(pi x) sin(pi y)),
   *   3D: u = (sin cos cos, cos sin cos, -2 cos cos sin)(pi x, pi y, pi z),
   *   p = prod_i cos(pi x_i),  eta = exp(a sum_i x_i / dim), a = ln(contrast).
   * Every velocity component is an eigenfunction of the Laplacian with
   * eigenvalue -dim pi^2, so the body force that balances it is
   *   f = dim pi^2 eta u - 2 eps(u) grad(eta) + grad(p).
   */
  template <int dim>
  class ManufacturedSolution
  {
  public:
    explicit ManufacturedSolution(double viscosity_contrast = 100.);

    dealii::Tensor<1, dim>
    velocity(const dealii::Point<dim> &x) const;

    /** grad u: entry [i][j] = d u_i / d x_j. */
    dealii::Tensor<2, dim>
    velocity_gradient(const dealii::Point<dim> &x) const;

    double
    pressure(const dealii::Point<dim> &x) const;

    double
    viscosity(const dealii::Point<dim> &x) const;

    dealii::Tensor<1, dim>
    body_force(const dealii::Point<dim> &x) const;

  private:
    double a;
  };
} // namespace strata::Scenes

// TemperatureSolver::compute_entropy_viscosity: the artificial diffusion
// of Guermond, Pasquetti and Popov (2011) per cell, from the residual of the
// two temperatures a step starts from (doc/method.md section 7).
#include <algorithm>
#include <cmath>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <limits>
#include <strata/energy/cell_velocity.h>
#include <strata/energy/temperature_solver.h>
#include <strata/energy/time_weights.h>
#include <vector>

namespace strata::Energy
{
  using internal::CellVelocity;

  template <int dim>
  void
  TemperatureSolver<dim>::compute_entropy_viscosity(
    const dealii::DoFHandler<dim>                    &stokes_dofs,
    const dealii::TrilinosWrappers::MPI::BlockVector &stokes_solution,
    const double                                      dt_before)
  {
    // doc/method.md section 7: nu_K = min(beta h |u|_K, c_R h^2 max |R_E| /
    // |E - mean E|_max), h the cell diameter over the degree,
    // E = (T - mean T)^2, R_E = R(T) |T - mean T|,
    // from T^n and T^{n-1} (lagged: the viscosity is known before the
    // step); the upper bound alone without a T^{n-1}.
    const unsigned int        k = fe.degree;
    const dealii::QGauss<dim> quadrature(k + 1);
    dealii::FEValues<dim>     values(mapping,
                                 fe,
                                 quadrature,
                                 dealii::update_values | dealii::update_gradients |
                                   dealii::update_hessians | dealii::update_JxW_values);
    // The first pass needs only values: no Hessians for it.
    dealii::FEValues<dim>               plain(mapping,
                                fe,
                                quadrature,
                                dealii::update_values | dealii::update_JxW_values);
    CellVelocity<dim>                   flow(mapping, stokes_dofs, quadrature, mesh_velocity);
    const unsigned int                  n_q      = quadrature.size();
    const bool                          residual = dt_before > 0;
    std::vector<double>                 T(n_q), T_before(n_q), lap(n_q), lap_before(n_q);
    std::vector<dealii::Tensor<1, dim>> grad(n_q), grad_before(n_q);
    const auto                          extrapolate = [&](const unsigned int q)
    { return residual ? 0.5 * (T[q] + T_before[q]) : T[q]; };

    // The global mean of T and the range of E.
    std::vector<double> sums(3, 0.); // int T, int T^2, volume
    double              t_min = std::numeric_limits<double>::max(), t_max = -t_min;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        plain.reinit(cell);
        plain.get_function_values(old_ghosted, T);
        if (residual)
          plain.get_function_values(older_ghosted, T_before);
        for (unsigned int q = 0; q < n_q; ++q)
        {
          const double t = extrapolate(q);
          sums[0] += plain.JxW(q) * t;
          sums[1] += plain.JxW(q) * t * t;
          sums[2] += plain.JxW(q);
          t_min = std::min(t_min, t);
          t_max = std::max(t_max, t);
        }
      }
    dealii::Utilities::MPI::sum(sums, comm, sums);
    t_min                = dealii::Utilities::MPI::min(t_min, comm);
    t_max                = dealii::Utilities::MPI::max(t_max, comm);
    const double mean    = sums[0] / sums[2];
    const double E_mean  = std::max(0., sums[1] / sums[2] - mean * mean);
    const double E_max   = std::max(std::pow(t_max - mean, 2), std::pow(t_min - mean, 2));
    const double E_range = std::max(E_max - E_mean, E_mean);

    const double kappa = parameters.diffusivity, H = parameters.internal_heating;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        values.reinit(cell);
        const auto &u     = flow.at(cell, stokes_solution);
        double      speed = 0;
        for (const auto &v : u)
          speed = std::max(speed, v.norm());
        const double h     = cell->diameter() / k;
        const double upper = parameters.entropy_beta * h * speed;
        double       nu    = upper;
        if (residual && E_range > 0)
        {
          values.get_function_values(old_ghosted, T);
          values.get_function_values(older_ghosted, T_before);
          values.get_function_gradients(old_ghosted, grad);
          values.get_function_gradients(older_ghosted, grad_before);
          values.get_function_laplacians(old_ghosted, lap);
          values.get_function_laplacians(older_ghosted, lap_before);
          double largest = 0;
          for (unsigned int q = 0; q < n_q; ++q)
          {
            const double R = (T[q] - T_before[q]) / dt_before +
                             0.5 * (u[q] * (grad[q] + grad_before[q])) -
                             0.5 * kappa * (lap[q] + lap_before[q]) - H;
            largest = std::max(largest, std::abs(R * (extrapolate(q) - mean)));
          }
          nu = std::min(upper, parameters.entropy_cr * h * h * largest / E_range);
        }
        artificial_viscosity(cell_index(cell)) = nu;
      }
    artificial_viscosity.compress(dealii::VectorOperation::insert);
  }

  template <int dim>
  double
  TemperatureSolver<dim>::max_artificial_viscosity() const
  {
    // The values are not negative: the largest is the maximum norm.
    return artificial_viscosity.linfty_norm();
  }

  template void
  TemperatureSolver<2>::compute_entropy_viscosity(
    const dealii::DoFHandler<2> &,
    const dealii::TrilinosWrappers::MPI::BlockVector &,
    double);
  template void
  TemperatureSolver<3>::compute_entropy_viscosity(
    const dealii::DoFHandler<3> &,
    const dealii::TrilinosWrappers::MPI::BlockVector &,
    double);
  template double
  TemperatureSolver<2>::max_artificial_viscosity() const;
  template double
  TemperatureSolver<3>::max_artificial_viscosity() const;
} // namespace strata::Energy

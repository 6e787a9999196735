#pragma once

// What the temperature assembly, its entropy viscosity and its heat-flow
// diagnostics share (source/energy/): the Stokes velocity at the quadrature
// points of a temperature cell, and the SUPG parameter.

#include <algorithm>
#include <cmath>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <strata/mesh/mesh_velocity.h>
#include <vector>

namespace strata::Energy::internal
{
  /**
   * The velocity that advects the temperature at the quadrature points of
   * a temperature cell: the Stokes velocity (the same triangulation cell
   * seen through the Stokes DoFHandler), less the velocity of the mesh
   * where the mesh moves (@p mesh_velocity not empty; doc/method.md
   * section 7, "The temperature on a moving mesh").
   */
  template <int dim>
  class CellVelocity
  {
  public:
    CellVelocity(const dealii::Mapping<dim>    &mapping,
                 const dealii::DoFHandler<dim> &stokes_dofs,
                 const dealii::Quadrature<dim> &quadrature,
                 const Mesh::VelocityAt<dim>   &mesh_velocity)
        : stokes_dofs(stokes_dofs)
        , mesh_velocity(mesh_velocity)
        , unit_points(quadrature.get_points())
        , flow(mapping, stokes_dofs.get_fe(), quadrature, dealii::update_values)
        , u(quadrature.size())
        , w(quadrature.size())
    {
    }

    const std::vector<dealii::Tensor<1, dim>> &
    at(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
       const dealii::TrilinosWrappers::MPI::BlockVector             &solution)
    {
      const typename dealii::DoFHandler<dim>::active_cell_iterator
        stokes_cell(&cell->get_triangulation(), cell->level(), cell->index(), &stokes_dofs);
      flow.reinit(stokes_cell);
      flow[dealii::FEValuesExtractors::Vector(0)].get_function_values(solution, u);
      if (mesh_velocity)
      {
        mesh_velocity(cell, unit_points, w);
        for (unsigned int q = 0; q < u.size(); ++q)
          u[q] -= w[q];
      }
      return u;
    }

  private:
    const dealii::DoFHandler<dim>        &stokes_dofs;
    const Mesh::VelocityAt<dim>          &mesh_velocity;
    const std::vector<dealii::Point<dim>> unit_points;
    dealii::FEValues<dim>                 flow;
    std::vector<dealii::Tensor<1, dim>>   u, w;
  };

  /**
   * The temperature element's values, gradients and weights at
   * @p quadrature, with the shape Hessians where SUPG needs them: it tests
   * the whole residual, the diffusion -kappa Laplacian(T) included
   * (doc/method.md, section 7). For the step's assembly and the heat flow
   * alike.
   */
  template <int dim>
  dealii::FEValues<dim>
  residual_values(const dealii::Mapping<dim>       &mapping,
                  const dealii::FiniteElement<dim> &fe,
                  const dealii::Quadrature<dim>    &quadrature,
                  const bool                        hessians)
  {
    return dealii::FEValues<dim>(mapping,
                                 fe,
                                 quadrature,
                                 dealii::update_values | dealii::update_gradients |
                                   dealii::update_JxW_values |
                                   (hessians ? dealii::update_hessians : dealii::update_default));
  }

  /** Streamline-upwind parameter of a cell of size h with speed |u|
   * (doc/method.md section 7). */
  inline double
  supg_tau(const double h, const double speed, const double kappa, const unsigned int degree)
  {
    if (speed <= 0)
      return 0;
    const double h_k = h / degree;
    const double pe  = speed * h_k / (2 * std::max(kappa, 1e-300));
    const double xi  = pe > 20 ? 1 - 1 / pe : (pe < 1e-6 ? pe / 3 : 1 / std::tanh(pe) - 1 / pe);
    return h_k / (2 * speed) * xi;
  }

  /**
   * The SUPG parameter of a box-shaped cell: supg_tau with h the cell's
   * length along the velocity of its fastest point @p u (the distance that
   * point travels to cross the cell, min_d extent_d |u| / |u_d|; Brooks &
   * Hughes 1982), which is between the shortest edge and the diameter.
   */
  template <int dim, typename CellIterator>
  double
  cell_supg_tau(const CellIterator                        &cell,
                const std::vector<dealii::Tensor<1, dim>> &u,
                const double                               kappa,
                const unsigned int                         degree)
  {
    dealii::Tensor<1, dim> fastest;
    for (const auto &v : u)
      if (v.norm_square() > fastest.norm_square())
        fastest = v;
    const double speed = fastest.norm();
    if (speed <= 0)
      return 0;
    double length = cell->diameter();
    for (unsigned int d = 0; d < dim; ++d)
      if (fastest[d] != 0)
        length = std::min(length, cell->extent_in_direction(d) * speed / std::abs(fastest[d]));
    return supg_tau(length, speed, kappa, degree);
  }
} // namespace strata::Energy::internal

#pragma once

#include <deal.II/base/function.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <strata/fe/stokes_dofs.h>

namespace strata::Postprocess
{
  /** Velocity measures of a solution. */
  struct VelocityStatistics
  {
    /** sqrt( int |u|^2 / |Omega| ). */
    double vrms = 0;
    /** Largest |u| at the Gauss points. */
    double max_speed = 0;
    /** min over cells of h_K / max|u|_K: the time to cross one cell
     * (infinite when nothing moves). */
    double min_crossing_time = 0;
  };

  template <int dim>
  VelocityStatistics
  velocity_statistics(const FE::StokesDofs<dim>                        &dofs,
                      const dealii::Mapping<dim>                       &mapping,
                      const dealii::TrilinosWrappers::MPI::BlockVector &solution);

  /** L1 and L2 norms of the velocity and pressure errors. */
  struct ErrorNorms
  {
    double u_L1 = 0, u_L2 = 0, p_L1 = 0, p_L2 = 0;
  };

  /**
   * Errors against @p exact (dim + 1 components), integrated with
   * QGauss(velocity degree + 2). The L1 norm of the velocity is
   * int sum_i |e_i|, the L2 norm sqrt(int |e|^2), as in deal.II's
   * VectorTools. @p solution must be ghosted.
   */
  template <int dim>
  ErrorNorms
  error_norms(const FE::StokesDofs<dim>                        &dofs,
              const dealii::Mapping<dim>                       &mapping,
              const dealii::TrilinosWrappers::MPI::BlockVector &solution,
              const dealii::Function<dim>                      &exact);

  /**
   * Errors of the exact solution's own approximations in the Stokes space,
   * computed from @p exact alone (no solve): the velocity's nodal
   * interpolant in the velocity space, the pressure's L2 projection on
   * each cell (the best approximation in the discontinuous pressure space).
   * The FE solution cannot do better than these in order, and a stable
   * element stays within a constant factor of them (the independent
   * references of the convergence tests, doc/benchmarks/manufactured.md).
   * Same norms and quadrature as error_norms().
   */
  template <int dim>
  ErrorNorms
  approximation_errors(const FE::StokesDofs<dim>   &dofs,
                       const dealii::Mapping<dim>  &mapping,
                       const dealii::Function<dim> &exact);
} // namespace strata::Postprocess

#pragma once

#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <strata/fe/velocity_shapes.h>
#include <strata/swarm/particle_set.h>
#include <vector>

namespace strata::Swarm
{
  /**
   * Moves the particles with the finite element velocity (doc/method.md
   * section 4; the paper's eq. 2): forward Euler, the RK2 midpoint rule or
   * classical RK4. The velocity of every stage is evaluated where the stage
   * point lies: in the particle's cell, or in the neighbouring cell (owned
   * or ghost) that contains the stage point, found by walking across faces.
   * The particles themselves move once, at the end of the step; the caller
   * then sorts them into their new cells and ranks (after moving the mesh,
   * if its faces move).
   *
   * Particles that a step would carry through a closed face (by the
   * curvature of the flow) are put back just inside; only faces marked open
   * let particles leave, and those are counted as lost by the ParticleSet.
   * With splitting, the deformation gradient is advanced as well,
   * F <- (I + dt L) F with L = grad u at the last stage point.
   */
  template <int dim>
  class Advector
  {
  public:
    /** @p open_faces: by boundary id, whether particles may leave there. */
    Advector(const dealii::DoFHandler<dim> &dof_handler, std::vector<bool> open_faces);

    /** Advance every particle by @p dt within the box [@p lower, @p upper]. */
    void
    advect(ParticleSet<dim>                                 &swarm,
           const dealii::TrilinosWrappers::MPI::BlockVector &ghosted_solution,
           double                                            dt,
           const dealii::Point<dim>                         &lower,
           const dealii::Point<dim>                         &upper);

  private:
    using cell_iterator = typename dealii::DoFHandler<dim>::active_cell_iterator;

    /**
     * u and grad u at the points x[first..last), which start in @p cell;
     * @p known: their unit-cell coordinates there (the particles' own), or
     * nullptr to compute them.
     */
    void
    evaluate(const cell_iterator                              &cell,
             const dealii::TrilinosWrappers::MPI::BlockVector &solution,
             unsigned int                                      first,
             unsigned int                                      last,
             const std::vector<dealii::Point<dim>>            *known);

    const dealii::DoFHandler<dim> &dof_handler;
    FE::VelocityShapes<dim>        shapes;
    std::vector<bool>              open;

    // Per particle of this rank, in cell order.
    std::vector<dealii::Point<dim>>     x;
    std::vector<dealii::Tensor<1, dim>> u;
    std::vector<dealii::Tensor<2, dim>> grad_u;
    std::vector<double>                 values;
  };
} // namespace strata::Swarm

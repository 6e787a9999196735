#pragma once

#include <strata/fe/velocity_shapes.h>
#include <strata/swarm/swarm.h>

#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>

#include <functional>
#include <vector>

namespace strata::Swarm
{
  /**
   * Moves the particles with the finite element velocity (method.md
   * section 4, eq. 2): forward Euler, the RK2 midpoint rule or classical
   * RK4. The velocity of every stage is evaluated where the stage point
   * lies: after each stage the particles are sorted into their new cells
   * (and ranks), so stage points may cross cell and rank boundaries.
   *
   * Particles that a stage would carry through a closed face (by the
   * curvature of the flow) are put back just inside; only faces marked open
   * let particles leave, and those are counted as lost by the Swarm.
   * With splitting, the deformation gradient is advanced as well,
   * F <- (I + dt L) F with L = grad u at the particle.
   */
  template <int dim>
  class Advector
  {
  public:
    /** @p open_faces: by boundary id, whether particles may leave there. */
    Advector(const dealii::DoFHandler<dim> &dof_handler,
             std::vector<bool>              open_faces);

    /** Advance every particle by @p dt within the box [@p lower, @p upper]. */
    void
    advect(Swarm<dim>                                       &swarm,
           const dealii::TrilinosWrappers::MPI::BlockVector &ghosted_solution,
           double                                            dt,
           const dealii::Point<dim>                         &lower,
           const dealii::Point<dim>                         &upper);

  private:
    /** Call @p action(particle, u, grad u) for every locally owned particle. */
    void
    for_each_particle(
      Swarm<dim>                                       &swarm,
      const dealii::TrilinosWrappers::MPI::BlockVector &solution,
      const std::function<void(typename dealii::Particles::ParticleHandler<dim>::particle_iterator &,
                               const dealii::Tensor<1, dim> &,
                               const dealii::Tensor<2, dim> &)> &action);

    const dealii::DoFHandler<dim> &dof_handler;
    FE::VelocityShapes<dim>        shapes;
    std::vector<bool>              open;
  };
} // namespace strata::Swarm

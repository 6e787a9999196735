#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/particles/particle_handler.h>

namespace strata::Swarm
{
  /** Wall seconds on this rank of the two parts of a plain step. */
  struct FloorTimes
  {
    double euler_seconds = 0;
    double sort_seconds  = 0;
  };

  /**
   * deal.II's floor for moving particles (a benchmark aid,
   * `Particles/Measure floor`, doc/particles.md): on a copy of the
   * particles, one forward Euler step of length dt with the velocity (the
   * first dim components of the solution), evaluated per cell by
   * FEPointEvaluation from the reference locations, then
   * ParticleHandler::sort_particles_into_subdomains_and_cells(). The
   * particles themselves are untouched. The copy's handler is kept between
   * calls, so that its search structures over the mesh are built once, as
   * those of the particles' own handler are.
   */
  template <int dim>
  class FloorProbe
  {
  public:
    FloorProbe(const dealii::Triangulation<dim> &triangulation,
               const dealii::Mapping<dim>       &mapping,
               unsigned int                      n_properties);

    /** Collective. Wall seconds on this rank. */
    FloorTimes
    time_plain_step(const dealii::Particles::ParticleHandler<dim>    &particles,
                    const dealii::DoFHandler<dim>                    &dof_handler,
                    const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                    double                                            dt);

  private:
    const dealii::Mapping<dim>             &mapping;
    dealii::Particles::ParticleHandler<dim> copy;
  };
} // namespace strata::Swarm

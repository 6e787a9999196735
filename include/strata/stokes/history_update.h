#pragma once

#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <strata/fe/field_at.h>
#include <strata/fe/integration_points.h>
#include <strata/fe/stokes_dofs.h>
#include <strata/rheology/averaging.h>
#include <strata/rheology/material_model.h>
#include <strata/swarm/particle_set.h>

namespace strata::Stokes
{
  /** What the history of the particles is updated with. */
  template <int dim>
  struct HistoryInputs
  {
    /** The integration points of the solve: with averaging, the cell law
     * is averaged over them with the weights of the assembly. */
    const FE::IntegrationPointSource<dim> *points            = nullptr;
    Rheology::Averaging                    averaging         = Rheology::Averaging::none;
    double                                 time              = 0;
    double                                 elastic_time_step = 0;
    FE::FieldAt<dim>                       temperature;
  };

  /**
   * After a converged step of length @p dt: advance the history carried by
   * every particle (stress, plastic strain) with the strain rate, spin and
   * pressure of the solution at the particle, through the material law's
   * update_history(). The new stress is the stress of the law the solve
   * used: the particle's own law, or, with viscosity averaging, the law
   * averaged over the cell's integration points with the assembly's
   * weights (Rheology::average_law_in_place, doc/rheology.md).
   */
  template <int dim>
  void
  update_particle_history(const FE::StokesDofs<dim>                        &dofs,
                          const dealii::TrilinosWrappers::MPI::BlockVector &ghosted_solution,
                          Swarm::ParticleSet<dim>                          &swarm,
                          const Rheology::MaterialModel<dim>               &model,
                          const HistoryInputs<dim>                         &inputs,
                          double                                            dt);

  /**
   * Set the particles' yield flags from @p ghosted_solution, the solution
   * that is about to be written, without advancing any history (the
   * history advances later, in update_particle_history(), with the same
   * solution). Does nothing for laws without a yield state.
   */
  template <int dim>
  void
  record_particle_yield_state(const FE::StokesDofs<dim>                        &dofs,
                              const dealii::TrilinosWrappers::MPI::BlockVector &ghosted_solution,
                              Swarm::ParticleSet<dim>                          &swarm,
                              const Rheology::MaterialModel<dim>               &model,
                              const HistoryInputs<dim>                         &inputs);
} // namespace strata::Stokes

#pragma once

#include <strata/energy/temperature_field.h>
#include <strata/fe/stokes_dofs.h>
#include <strata/rheology/material_model.h>
#include <strata/swarm/swarm.h>

#include <deal.II/lac/trilinos_parallel_block_vector.h>

namespace strata::Stokes
{
  /**
   * After a converged step of length @p dt: advance the history carried by
   * every particle (stress, plastic strain) with the strain rate, spin and
   * pressure of the solution at the particle, through the material law's
   * update_history(). The particles are the integration points, so this is
   * the same state the last solve used.
   */
  template <int dim>
  void
  update_particle_history(const FE::StokesDofs<dim>                        &dofs,
                          const dealii::TrilinosWrappers::MPI::BlockVector &ghosted_solution,
                          Swarm::Swarm<dim>                                &swarm,
                          const Rheology::MaterialModel<dim>               &model,
                          double                                            time,
                          double                                            dt,
                          double                                            elastic_time_step,
                          const Energy::TemperatureAt<dim>                 &temperature = {});
} // namespace strata::Stokes

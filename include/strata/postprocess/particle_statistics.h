#pragma once

#include <deal.II/base/symmetric_tensor.h>
#include <strata/swarm/particle_set.h>
#include <utility>
#include <vector>

namespace strata::Postprocess
{
  /** Statistics of the history the particles carry (global). */
  template <int dim>
  struct ParticleHistoryStatistics
  {
    /** Weight-averaged deviatoric stress (Pa). */
    dealii::SymmetricTensor<2, dim> mean_stress;
    /** Largest second invariant sqrt(tau : tau / 2) (Pa). */
    double max_stress_II = 0;
    /** Volume fraction of the particles that yielded in the last step. */
    double yielding_fraction = 0;
    /** Largest accumulated plastic strain. */
    double max_plastic_strain = 0;
  };

  /** The statistics over all particles; fields the swarm does not carry
   * stay zero. */
  template <int dim>
  ParticleHistoryStatistics<dim>
  particle_history_statistics(const Swarm::ParticleSet<dim> &swarm);
  /** Volume and centroid of each material, from the particles' weights
   * (global); @p n_materials entries. */
  template <int dim>
  std::vector<std::pair<double, dealii::Point<dim>>>
  material_centroids(const Swarm::ParticleSet<dim> &swarm, unsigned int n_materials);
} // namespace strata::Postprocess

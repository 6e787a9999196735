#pragma once

#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>
#include <functional>
#include <vector>

namespace dealii
{
  template <int dim, int spacedim>
  class DoFHandler;
  template <int dim, int spacedim>
  class Mapping;
  namespace Particles
  {
    template <int dim, int spacedim>
    class ParticleHandler;
  }
} // namespace dealii

namespace strata::Mesh
{
  /**
   * Per active cell (locally owned and ghost): whether the particles in it
   * carry more than one material (property @p material_slot). The ghost
   * particles must be current (ParticleHandler::exchange_ghost_particles).
   */
  template <int dim>
  std::vector<bool>
  mixed_cells(const dealii::Particles::ParticleHandler<dim, dim> &particles,
              const dealii::Triangulation<dim>                   &triangulation,
              unsigned int                                        material_slot);

  /** The same from the initial material layout at the vertices and the
   * centre of each cell (runs without particles). */
  template <int dim>
  std::vector<bool>
  mixed_cells(const dealii::Triangulation<dim>                              &triangulation,
              const std::function<unsigned int(const dealii::Point<dim> &)> &material_at);

  /** 1 on the locally owned cells that are @p mixed or have a mixed face
   * neighbour (refined neighbours included), 0 elsewhere. */
  template <int dim>
  dealii::Vector<float>
  interface_indicator(const dealii::Triangulation<dim> &triangulation,
                      const std::vector<bool>          &mixed);

  /** h |edot|_II at the centre of each locally owned cell, from the
   * velocity (block 0) of the ghosted Stokes @p solution. */
  template <int dim>
  dealii::Vector<float>
  strain_rate_indicator(const dealii::DoFHandler<dim, dim>               &stokes_dofs,
                        const dealii::Mapping<dim, dim>                  &mapping,
                        const dealii::TrilinosWrappers::MPI::BlockVector &solution);

  /** Kelly's estimator of the velocity (block 0) of the ghosted Stokes
   * @p solution, on the locally owned cells. */
  template <int dim>
  dealii::Vector<float>
  velocity_indicator(const dealii::DoFHandler<dim, dim>               &stokes_dofs,
                     const dealii::Mapping<dim, dim>                  &mapping,
                     const dealii::TrilinosWrappers::MPI::BlockVector &solution);

  /** Kelly's estimator of the ghosted temperature @p T. */
  template <int dim>
  dealii::Vector<float>
  temperature_indicator(const dealii::DoFHandler<dim, dim>          &temperature_dofs,
                        const dealii::Mapping<dim, dim>             &mapping,
                        const dealii::TrilinosWrappers::MPI::Vector &T);

  /**
   * sum_i weights[i] indicators[i] / max(indicators[i]), the maxima over
   * all ranks (an indicator that is zero everywhere adds nothing).
   */
  dealii::Vector<float>
  combine_indicators(const std::vector<dealii::Vector<float>> &indicators,
                     const std::vector<double>                &weights,
                     MPI_Comm                                  comm);
} // namespace strata::Mesh

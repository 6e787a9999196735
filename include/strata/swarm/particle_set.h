#pragma once

#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/particles/particle_handler.h>
#include <functional>
#include <strata/swarm/property_layout.h>
#include <strata/swarm/swarm_parameters.h>

namespace strata::Swarm
{
  /**
   * The Lagrangian particles: their handler on the Stokes triangulation, the
   * layout of their properties, and their creation. Knows nothing of Stokes:
   * advection, population control and integration weights are separate
   * classes that work on a ParticleSet.
   */
  template <int dim>
  class ParticleSet
  {
  public:
    ParticleSet(const dealii::parallel::distributed::Triangulation<dim> &triangulation,
                const dealii::Mapping<dim>                              &mapping,
                const SwarmParameters                                   &parameters,
                PropertyLayout                                           layout);

    /** Sets the history properties of a new particle at a position. */
    using Initializer = std::function<void(const dealii::Point<dim> &, dealii::ArrayView<double>)>;

    /**
     * Create the initial particles of every locally owned cell, with the
     * material @p material_at gives at their positions. Positions depend only
     * on the cell and the seed, not on the number of MPI ranks.
     */
    void
    generate(const std::function<unsigned int(const dealii::Point<dim> &)> &material_at,
             const Initializer                                             &initial_history = {});

    /** Put particles into the cells (and onto the ranks) where they are now. */
    void
    sort();

    dealii::Particles::ParticleHandler<dim> &
    handler()
    {
      return particles;
    }

    const dealii::Particles::ParticleHandler<dim> &
    handler() const
    {
      return particles;
    }

    const PropertyLayout &
    layout() const
    {
      return property_layout;
    }

    const SwarmParameters &
    parameters() const
    {
      return prm;
    }

    const dealii::Mapping<dim> &
    mapping() const
    {
      return geometry;
    }

    const dealii::parallel::distributed::Triangulation<dim> &
    triangulation() const
    {
      return tria;
    }

    /** Whether the particles of @p cell carry more than one material. */
    bool
    mixed_materials(const typename dealii::Triangulation<dim>::active_cell_iterator &cell) const;

    /** The most particles @p cell should keep: 'Maximum particles per
     * cell', or for a cell of mixed materials whose weights differ
     * (SwarmParameters::mixed_weights) the mixed cells' maximum. */
    unsigned int
    max_particles(const typename dealii::Triangulation<dim>::active_cell_iterator &cell) const;

    /** Seconds spent in sort() since the last call, this rank. */
    double
    take_sort_seconds();

    /** Particles lost (left the domain) since the last call, this rank. */
    unsigned long
    take_lost();

    /**
     * A globally unique id for a new particle: this rank's next free
     * index, spaced by the number of ranks.
     */
    dealii::types::particle_index
    new_particle_id();

    /** This rank's counter of new_particle_id() (for a checkpoint). */
    dealii::types::particle_index
    id_counter() const
    {
      return next_id;
    }

    /** Restore id_counter(); ids stay unique if @p counter times the number
     * of ranks exceeds every id in use. */
    void
    set_id_counter(const dealii::types::particle_index counter)
    {
      next_id = counter;
    }

  private:
    const SwarmParameters                                   &prm;
    const dealii::parallel::distributed::Triangulation<dim> &tria;
    const dealii::Mapping<dim>                              &geometry;
    PropertyLayout                                           property_layout;
    dealii::Particles::ParticleHandler<dim>                  particles;
    unsigned long                                            lost         = 0;
    double                                                   sort_seconds = 0;
    dealii::types::particle_index                            next_id      = 0;
    unsigned int                                             rank = 0, n_ranks = 1;
  };
} // namespace strata::Swarm

#pragma once

#include <boost/signals2/connection.hpp>
#include <deal.II/base/array_view.h>
#include <deal.II/base/point.h>
#include <functional>
#include <set>
#include <strata/swarm/particle_set.h>
#include <vector>

namespace strata::Swarm
{
  /** The particle census of a step (global numbers). */
  struct Census
  {
    unsigned long long n_particles   = 0;
    unsigned int       min_per_cell  = 0;
    unsigned int       max_per_cell  = 0;
    double             mean_per_cell = 0;
    /** Cells whose particles carry more than one material (an interface
     * inside them), and the particles those hold. */
    unsigned long long mixed_cells              = 0;
    unsigned long long particles_in_mixed_cells = 0;
    unsigned long long added                    = 0;
    unsigned long long split                    = 0;
    unsigned long long removed                  = 0;
    /** Left the domain through open faces. */
    unsigned long long lost = 0;
    /** Filled particles that took the initial layout's material because no
     * particle was near (should stay 0). */
    unsigned long long from_layout = 0;
    /** Wall seconds (largest over the ranks) of the last move: advection
     * (velocity evaluation and position updates), sorting into cells and
     * ranks, and population control. */
    double advect_seconds  = 0;
    double sort_seconds    = 0;
    double control_seconds = 0;
    /** With `Measure floor`: wall seconds (largest over the ranks)
     * of deal.II's plain Euler step and sort on the same particles. */
    bool   floor_measured      = false;
    double floor_euler_seconds = 0;
    double floor_sort_seconds  = 0;
  };

  /**
   * Keeps every cell populated after the particles moved (doc/method.md
   * section 4):
   * - split particles whose local volume is stretched beyond the threshold
   *   into two, at the centres of the halves of the stretched volume, with
   *   the history copied and the weight shared;
   * - remove the most crowded particles of cells above the maximum (one of
   *   the closest pair, its weight going to the other);
   * - fill cells below the minimum, and cells whose particles the weight
   *   scheme cannot integrate with w >= 0, at the points of the cell farthest from
   *   the particles already there, with the properties of the nearest
   *   particle of the cell or, for an empty cell, of its neighbours.
   * Decisions depend only on positions, so they are the same for any number
   * of MPI ranks.
   */
  template <int dim>
  class PopulationControl
  {
  public:
    /** Whether the weight scheme can integrate a cell's particles. */
    using Feasibility =
      std::function<bool(const typename dealii::Triangulation<dim>::active_cell_iterator &)>;

    /** @p layout: the material where no particle is near (last resort). */
    PopulationControl(std::function<unsigned int(const dealii::Point<dim> &)> layout,
                      std::vector<bool>                                       open_faces);

    ~PopulationControl();

    /** Not copyable: the cached vertex-to-cell map is cleared by a
     * triangulation signal bound to this object. */
    PopulationControl(const PopulationControl &) = delete;
    PopulationControl &
    operator=(const PopulationControl &) = delete;

    /**
     * Split, thin out and fill (also cells whose particles the weight scheme
     * cannot integrate, per @p feasible); returns the census after it.
     */
    Census
    apply(ParticleSet<dim>         &swarm,
          const Feasibility        &feasible,
          const dealii::Point<dim> &lower,
          const dealii::Point<dim> &upper);

    /** The census without changing anything. */
    static Census
    count(const ParticleSet<dim> &swarm);

  private:
    unsigned long
    split(ParticleSet<dim>         &swarm,
          const dealii::Point<dim> &lower,
          const dealii::Point<dim> &upper);

    unsigned long
    thin_out(ParticleSet<dim> &swarm);

    unsigned long
    fill(ParticleSet<dim> &swarm, const Feasibility &feasible, unsigned long &from_layout);

    /** Add @p n_new particles to @p cell where it is emptiest. */
    void
    add_particles(ParticleSet<dim>                                                &swarm,
                  const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
                  unsigned int                                                     n_new,
                  unsigned int                                                     n_candidates_1d,
                  unsigned long                                                   &from_layout);

    std::function<unsigned int(const dealii::Point<dim> &)> material_layout;
    std::vector<bool>                                       open;
    /** The cells around each vertex, for empty cells that take properties
     * from their neighbours: built when first needed, kept until the
     * triangulation changes (refinement, repartitioning; not mesh motion,
     * which keeps the topology). */
    std::vector<std::set<typename dealii::Triangulation<dim>::active_cell_iterator>> vertex_cells;
    boost::signals2::connection                                                      mesh_changed;
    /** add_particles' scratch: the candidate donors of a new particle's
     * properties, their squared distances and materials. */
    std::vector<double>                          donor_distance, donor_material;
    std::vector<dealii::ArrayView<const double>> donor_properties;
  };
} // namespace strata::Swarm

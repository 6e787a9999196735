#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <functional>
#include <memory>
#include <ostream>
#include <strata/swarm/advection.h>
#include <strata/swarm/floor_probe.h>
#include <strata/swarm/particle_points.h>
#include <strata/swarm/particle_set.h>
#include <strata/swarm/population_control.h>
#include <vector>

namespace strata::Swarm
{
  /**
   * The Lagrangian integration points of a run, in one place for the
   * orchestrator: the swarm, its advection, its population control and the
   * integration points it provides to the Stokes assembly.
   */
  template <int dim>
  class LagrangianPoints
  {
  public:
    /**
     * @p layout gives the initial material (and the last-resort material of
     * refilled cells); @p open_faces, by boundary id, where particles may
     * leave the box; @p surface_faces, by boundary id, the free surfaces
     * (particles are not held below the box there but below the moved
     * surface: keep_below_free_surface()).
     */
    LagrangianPoints(const dealii::parallel::distributed::Triangulation<dim> &triangulation,
                     const dealii::Mapping<dim>                              &mapping,
                     const dealii::DoFHandler<dim>                           &dof_handler,
                     const SwarmParameters                                   &parameters,
                     unsigned int                                             n_gauss_1d,
                     std::function<unsigned int(const dealii::Point<dim> &)>  layout,
                     std::vector<bool>                                        open_faces,
                     std::vector<bool>                                        surface_faces,
                     PropertyLayout                                           properties,
                     typename ParticleSet<dim>::Initializer                   initial_history);

    /** Create the initial particles, replacing any (and fill cells that
     * the weights cannot integrate); returns their census. */
    Census
    generate(const dealii::Point<dim> &lower, const dealii::Point<dim> &upper);

    /**
     * Advect by @p dt, each stage with the velocity @p velocity gives for
     * its time, from the mesh [@p mesh_lower, @p mesh_upper] as it is into
     * the box [@p lower, @p upper] of the end of the step, call
     * @p move_mesh (if given: the mesh follows moving faces or a free
     * surface; the particles above a free surface are put back under it),
     * sort, call
     * @p change_mesh (if given: the mesh adapts, the particles
     * moving with their cells; it calls points().geometry_changed(), as
     * Simulator::change_mesh does), then split, thin out and fill; returns
     * the census (its times without those of @p change_mesh).
     */
    Census
    move(StageVelocity               &velocity,
         double                       dt,
         const dealii::Point<dim>    &mesh_lower,
         const dealii::Point<dim>    &mesh_upper,
         const dealii::Point<dim>    &lower,
         const dealii::Point<dim>    &upper,
         const std::function<void()> &move_mesh   = {},
         const std::function<void()> &change_mesh = {});

    /** The integration points for the Stokes assembly. */
    ParticlePoints<dim> &
    points()
    {
      return *integration_points;
    }

    ParticleSet<dim> &
    swarm()
    {
      return particles;
    }

    /** A warning on @p out (collective) if cells had no particles at the
     * last assembly of step @p step and fell back to Gauss points. */
    void
    warn_about_fallback_cells(unsigned int step, std::ostream &out, bool print) const;

    /** Load-balancing weight of a cell: 1000 plus its particles' cost. */
    unsigned int
    cell_weight(const typename dealii::Triangulation<dim>::cell_iterator &cell,
                typename dealii::Triangulation<dim>::CellStatus           status) const;

  private:
    std::function<unsigned int(const dealii::Point<dim> &)> layout;
    typename ParticleSet<dim>::Initializer                  initial_history;
    const dealii::DoFHandler<dim>                          &dof_handler;
    ParticleSet<dim>                                        particles;
    std::unique_ptr<ParticlePoints<dim>>                    integration_points;
    Advector<dim>                                           advector;
    PopulationControl<dim>                                  population;
    std::unique_ptr<FloorProbe<dim>>                        floor_probe;
    std::vector<bool>                                       surface_faces;
    bool                                                    any_surface = false;
  };
} // namespace strata::Swarm

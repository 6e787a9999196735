#pragma once

#include <boost/signals2/connection.hpp>
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <memory>
#include <strata/fe/point_velocity.h>
#include <strata/swarm/particle_set.h>
#include <strata/swarm/stage_velocity.h>
#include <vector>

namespace dealii::GridTools
{
  template <int dim, int spacedim>
  class Cache;
}

namespace strata::Swarm
{
  /**
   * Moves the particles with the finite element velocity (doc/method.md
   * section 4; the paper's eq. 2): forward Euler, the RK2 midpoint rule or
   * classical RK4. The velocity of every stage is evaluated where the stage
   * point lies: in the particle's cell, or in the neighbouring cell (owned
   * or ghost) that contains the stage point, found by deal.II's cell search
   * from the particle's cell; a stage point outside the box (beyond a
   * face) takes the velocity at the nearest point of the box. Values and gradients come from
   * FE::PointVelocity, with the particles' mapping. The particles themselves move once, at the end
   * of the step; the caller then sorts them into their new cells and ranks (after moving the mesh,
   * if its faces move).
   *
   * Particles that a step would carry through a closed face (by the
   * curvature of the flow) are put back just inside; only faces marked open
   * let particles leave, and those are counted as lost by the ParticleSet.
   * With splitting, the deformation gradient is advanced as well,
   * F <- (I + dt L) F with L = grad u at the last stage point; without
   * splitting, grad u is not evaluated.
   */
  template <int dim>
  class Advector
  {
  public:
    /** @p open_faces: by boundary id, whether particles may leave there. */
    Advector(const dealii::Mapping<dim>    &mapping,
             const dealii::DoFHandler<dim> &dof_handler,
             std::vector<bool>              open_faces);
    ~Advector();

    /** Advance every particle by @p dt within the box [@p lower, @p upper]
     * of the end of the step, each stage with the velocity @p velocity
     * gives for its time; the stage points stay in the mesh as it is,
     * [@p mesh_lower, @p mesh_upper] (different when faces move). */
    void
    advect(ParticleSet<dim>         &swarm,
           StageVelocity            &velocity,
           double                    dt,
           const dealii::Point<dim> &mesh_lower,
           const dealii::Point<dim> &mesh_upper,
           const dealii::Point<dim> &lower,
           const dealii::Point<dim> &upper);

  private:
    using cell_iterator = typename dealii::DoFHandler<dim>::active_cell_iterator;

    /**
     * u and grad u at the points x (the scratch of one cell's particles),
     * which start in @p cell;
     * @p known: their unit-cell coordinates there (the particles' own), or
     * nullptr to compute them; grad u only if @p gradients.
     */
    void
    evaluate(const cell_iterator                              &cell,
             const dealii::TrilinosWrappers::MPI::BlockVector &solution,
             const std::vector<dealii::Point<dim>>            *known,
             bool                                              gradients);

    /** Unit-cell coordinates of @p points in @p cell (not finite where
     * the mapping cannot invert). On an axis-aligned box cell with a
     * multilinear mapping, directly: Newton's inversion of MappingQ1 costs
     * about 40 ns per point, a third of the advection (doc/particles.md). */
    void
    to_unit_cell(const cell_iterator                        &cell,
                 dealii::ArrayView<const dealii::Point<dim>> points,
                 dealii::ArrayView<dealii::Point<dim>>       unit_points) const;

    /**
     * The cell (owned or ghost) that holds @p point and the unit-cell
     * point there; for a point outside the box, the cell that holds the
     * nearest point of the box (@p cell itself when it does, without a
     * search); if none does, @p cell and the point of it nearest to
     * @p unit (the point's unit-cell coordinates in @p cell, possibly
     * outside [0, 1]; the cell's centre if they are not finite, where the
     * mapping could not invert).
     */
    std::pair<cell_iterator, dealii::Point<dim>>
    locate(const cell_iterator      &cell,
           const dealii::Point<dim> &point,
           dealii::Point<dim>        unit) const;

    const dealii::Mapping<dim> &mapping;
    /** The mapping is MappingQ of degree 1 (box cells map directly). */
    bool                                                multilinear = false;
    const dealii::DoFHandler<dim>                      &dof_handler;
    FE::PointVelocity<dim>                              velocity;
    std::unique_ptr<dealii::GridTools::Cache<dim, dim>> cache;
    boost::signals2::scoped_connection                  mesh_moved;
    std::vector<bool>                                   open;
    // The corners of the mesh as it is during the stages (before it moves).
    dealii::Point<dim> box_lower, box_upper;

    // Scratch per particle of the cell being moved (kept between cells and
    // steps: no allocation once the fullest cell has been seen).
    std::vector<typename dealii::Particles::ParticleHandler<dim>::particle_iterator> particles;
    std::vector<dealii::Point<dim>>                                                  x0, xi0, x;
    std::vector<dealii::Tensor<1, dim>>                                              u, k, step;
    std::vector<dealii::Tensor<2, dim>>                                              grad_u;
    std::vector<dealii::Point<dim>> unit, inside_unit;
    std::vector<unsigned int>       inside, outside;
  };
} // namespace strata::Swarm

#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>
#include <functional>
#include <memory>
#include <strata/core/reversal_monitor.h>
#include <strata/mesh/free_surface_parameters.h>
#include <strata/mesh/mesh_velocity.h>
#include <utility>
#include <vector>

namespace dealii::parallel::distributed
{
  template <int dim, typename VectorType, int spacedim>
  class SolutionTransfer;
}

namespace strata::Mesh
{
  /**
   * A free surface on faces of the box (doc/free-surface.md): the vertices
   * of those faces move with the flow, the interior ones by a Laplace
   * smoothing of that motion, the other faces' vertices only along them.
   *
   * The mesh is moved by moving the triangulation's vertices, so that
   * everything that reads the geometry (mapping, particles, cell search)
   * sees the moved mesh. p4est keeps the refinement of the coarse cells,
   * not vertices: the vertex positions are also kept as a continuous Q1
   * field, which goes with the cells when the mesh changes (repartitioning,
   * adaptation) and is written back into the vertices afterwards.
   * Hanging vertices stay at the midpoints of their coarse edges (the
   * field's hanging-node constraints), so cells stay conforming.
   */
  template <int dim>
  class FreeSurface
  {
  public:
    /** @p free_faces: by boundary id, the faces that are free surfaces. */
    FreeSurface(dealii::parallel::distributed::Triangulation<dim> &triangulation,
                const FreeSurfaceParameters                       &parameters,
                std::vector<bool>                                  free_faces);
    ~FreeSurface();

    /** The faces that are free surfaces, by boundary id. */
    const std::vector<bool> &
    faces() const
    {
      return free;
    }

    /**
     * Raise the box top by @p height (a function of the horizontal
     * coordinates; the vertical one of its argument is the box top): each
     * vertex by height times its height above @p bottom over @p top -
     * @p bottom. For a mesh not yet set up (before setup()).
     */
    void
    raise_initial_topography(const std::function<double(const dealii::Point<dim> &)> &height,
                             double                                                   bottom,
                             double                                                   top);

    /** The DoFs of the mesh motion on the mesh as it is, and the vertex
     * positions read from it (after the mesh is built or restored). */
    void
    setup();

    /**
     * The mesh velocity for the Stokes velocity of @p solution (ghosted,
     * block 0 the velocity) on @p stokes_dofs: on the free faces the
     * surface motion (FreeSurfaceParameters::motion) of a lumped L2
     * projection of u.n, inside the solution of a Laplace problem for each
     * component with it as boundary value, zero normal motion on the
     * other faces. With a topography diffusivity, the surface's vertical
     * motion over the step @p dt that follows includes the diffusion of
     * its height (diffuse()). With @p observe false (the same step again,
     * shortened), the surface velocity is not observed again for
     * oscillating().
     */
    void
    compute_velocity(const dealii::DoFHandler<dim>                    &stokes_dofs,
                     const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                     double                                            dt,
                     bool                                              observe = true);

    /**
     * With box faces that move (Left, Right, Front, Back): the velocity
     * of the box's own motion (Mesh::MovingBox::point_velocity()) over the
     * step that compute_velocity() is called for next, which the mesh
     * then takes in the horizontal directions (the surface's vertical
     * motion is relative to it); empty: the side faces stay.
     */
    void
    set_box_motion(std::function<dealii::Tensor<1, dim>(const dealii::Point<dim> &)> velocity)
    {
      box_motion = std::move(velocity);
    }

    /** The last computed velocity (compute_velocity()) as a field on the
     * cells of the mesh, for the temperature's advection; it reads the
     * velocity when it is called. */
    VelocityAt<dim>
    mesh_velocity() const;

    /** Move the vertices by @p dt times the last computed velocity and
     * fire the triangulation's mesh_movement signal; returns the number
     * of cells the move inverted (collective; inverted_cells()). */
    unsigned long long
    move(double dt);

    /** Before the mesh changes: the vertex positions go with the cells. */
    void
    prepare_for_change();

    /** After the mesh changed: the DoFs of the new mesh, the vertices
     * written back from the positions carried along. */
    void
    finish_change();

    /** Attach the vertex positions to the mesh before it is saved for a
     * checkpoint (after the other modules' data). */
    void
    prepare_for_serialization();

    /** After the mesh was loaded and setup(): read the vertex positions
     * back and move the vertices there (on any number of ranks). */
    void
    deserialize();

    /** Lowest and highest vertical coordinate of the free surface's
     * vertices (collective). */
    std::pair<double, double>
    height_range() const;

    /**
     * Whether the surface shows the instability of a surface load lagging
     * behind the surface (Kaus et al. 2010's "drunken sailor"): its
     * velocity reversed direction and grew in each of the last three
     * velocities computed (Core::ReversalMonitor).
     */
    bool
    oscillating() const
    {
      return reversals.unstable();
    }

  private:
    /** The number of cells (over all ranks) with a corner whose Jacobian
     * determinant is not positive: inverted or degenerate (collective). */
    unsigned long long
    inverted_cells() const;

    /** Whether @p face of a cell lies on a free surface. */
    template <typename FaceIterator>
    bool
    on_free_face(const FaceIterator &face) const;

    /** DoFs, constraints and vectors on the mesh as it is. */
    void
    distribute();

    /** positions (owned entries) from the vertices of the owned cells. */
    void
    read_vertices();

    /** The vertices of the owned and ghost cells from ghosted_positions. */
    void
    write_vertices();

    /** A transfer of the positions across a mesh change or a checkpoint
     * (into `transfer`, kept until the change or the save is done). */
    void
    start_transfer();

    /** positions just transferred: hanging nodes fixed, the ghosts
     * updated and the vertices moved to them. */
    void
    adopt_transferred_positions();

    /** Free-surface boundary values (ghosted) of the mesh velocity. */
    dealii::TrilinosWrappers::MPI::Vector
    surface_velocity(const dealii::DoFHandler<dim>                    &stokes_dofs,
                     const dealii::TrilinosWrappers::MPI::BlockVector &solution) const;

    /**
     * The surface motion @p motion (ghosted) with its vertical component
     * on the free faces replaced by (h' - h) / dt, h the surface's height
     * and h' the solution of the diffusion step
     * (M + dt kappa K) h' = M (h + dt w), w that vertical component, M the
     * lumped mass and K the stiffness of the surface's own Laplacian
     * (tangential gradients) on the free faces.
     */
    dealii::TrilinosWrappers::MPI::Vector
    diffuse(const dealii::TrilinosWrappers::MPI::Vector &motion, double dt) const;

    /** The solution (owned entries, @p constraints distributed) of the
     * symmetric positive definite problem that @p assemble_cell assembles
     * cell by cell (its matrix and right-hand side zeroed before each
     * cell) on the motion's DoFs, by CG with AMG to 1e-12 of the
     * right-hand side. */
    dealii::TrilinosWrappers::MPI::Vector
    solve(const dealii::AffineConstraints<double>             &constraints,
          const std::function<void(const typename dealii::DoFHandler<dim>::active_cell_iterator &,
                                   dealii::FullMatrix<double> &,
                                   dealii::Vector<double> &)> &assemble_cell) const;

    dealii::parallel::distributed::Triangulation<dim> &triangulation;
    const FreeSurfaceParameters                        prm;
    const std::vector<bool>                            free;
    const dealii::FESystem<dim>                        fe;
    dealii::DoFHandler<dim>                            dof_handler;
    dealii::IndexSet                                   owned, relevant;
    /** Hanging-node constraints of the positions. */
    dealii::AffineConstraints<double>     hanging;
    dealii::TrilinosWrappers::MPI::Vector positions, ghosted_positions, velocity;
    std::unique_ptr<dealii::parallel::distributed::
                      SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::Vector, dim>>
      transfer;
    /** The surface velocity of the last step (owned entries; empty after
     * a mesh change) and the watch on its reversals. */
    dealii::TrilinosWrappers::MPI::Vector last_surface_velocity;
    Core::ReversalMonitor                 reversals;
    /** The velocity of the moving box faces' frame (set_box_motion()). */
    std::function<dealii::Tensor<1, dim>(const dealii::Point<dim> &)> box_motion;
  };
} // namespace strata::Mesh

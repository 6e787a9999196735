#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <memory>
#include <strata/fe/stokes_dofs.h>
#include <strata/fe/velocity_boundary.h>
#include <strata/stokes/solver_parameters.h>
#include <vector>

namespace strata::Stokes
{
  /**
   * A geometric multigrid V-cycle for the viscous block A of the Stokes
   * system, on the levels of the p4est hierarchy (local smoothing, so that
   * adapted meshes with hanging nodes work), as a preconditioner in place of
   * AMG (doc/method.md section 9, 'Geometric multigrid').
   *
   * - The finest level of each cell is its own assembled velocity block:
   *   the assembler hands every active cell's matrix, built at its
   *   integration points (particles or Gauss points), to add_cell(). So the
   *   V-cycle's finest operator is A itself, viscosity jumps inside cells
   *   included.
   * - Coarser cells are assembled on their Gauss points with one viscosity
   *   per cell: the arithmetic mean over the active cells below them of
   *   each active cell's trace(A_K) / trace(A_K at viscosity 1), and with
   *   the augmentation gamma eta B_K^T M_K^{-1} B_K where the fine level
   *   has it.
   * - Smoother: Chebyshev of the given degree with the inverse diagonal;
   *   coarse level: one AMG V-cycle (a direct solve when it is a few cells).
   * - Boundary conditions on the levels are homogeneous: the components
   *   the face kind prescribes (free slip and normal velocity: the normal
   *   one; no slip and velocity: all, except that a velocity prescribed on
   *   a region of a face constrains the normal component only).
   *
   * Needs a triangulation with the multigrid hierarchy
   * (construct_multigrid_hierarchy, limit_level_difference_at_vertices).
   */
  template <int dim>
  class VelocityMultigrid
  {
  public:
    /** Face kinds and regions from @p boundary; the smoother's degree and
     * the coarse AMG's settings from @p parameters. */
    VelocityMultigrid(const dealii::Mapping<dim>      &mapping,
                      const FE::VelocityBoundary<dim> &boundary,
                      const SolverParameters          &parameters);
    ~VelocityMultigrid();

    /** The velocity DoFs on every level, the level constraints and matrix
     * patterns, the map to the system's velocity block: after every mesh
     * change, once @p dofs are distributed. */
    void
    reinit(const FE::StokesDofs<dim> &dofs);

    /** Zero the level matrices: an assembly of A begins. */
    void
    begin_assembly();

    /**
     * Add the velocity block of @p cell's local system matrix @p local
     * (unconstrained, the DoFs of the Stokes element in its order) to the
     * cell's level, and record its trace for the coarser levels.
     */
    void
    add_cell(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
             const dealii::FullMatrix<double>                             &local);

    /**
     * After an assembly: the coarser cells' matrices, smoothers and the
     * coarse solver. @p A is the system's velocity block (for the rows of
     * constrained DoFs), @p augmentation the system's gamma.
     */
    void
    build(const dealii::TrilinosWrappers::SparseMatrix &A, double augmentation);

    /** One V-cycle: dst ~ A^{-1} src (velocity block vectors). */
    void
    vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
          const dealii::TrilinosWrappers::MPI::Vector &src) const;

  private:
    struct Data;
    std::unique_ptr<Data> data;
  };
} // namespace strata::Stokes

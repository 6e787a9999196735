#pragma once

#include <cstdint>
#include <deal.II/lac/trilinos_block_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <memory>
#include <mpi.h>
#include <strata/fe/stokes_dofs.h>
#include <strata/stokes/cell_block_inverse.h>

namespace dealii::TrilinosWrappers
{
  class PreconditionAMG;
}

namespace strata::Stokes
{
  template <int dim>
  class VelocityMultigrid;

  /**
   * The discrete Stokes saddle-point system
   *   [A  s B^T] [u  ]   [f  ]
   *   [s B  0  ] [p/s] = [s g]
   * with the pressure scaled by s (see pressure_scaling), the matching
   * right-hand side, and the cell-wise inverse of the scaled Schur complement
   * approximation (the cells' own Schur complements, or s^2 M_p(1/eta)).
   */
  template <int dim>
  struct StokesSystem
  {
    StokesSystem();
    ~StokesSystem();

    /** Allocate for the DoFs and their constraints (after every mesh change). */
    void
    reinit(const FE::StokesDofs<dim> &dofs, MPI_Comm comm);

    dealii::TrilinosWrappers::BlockSparseMatrix matrix;
    dealii::TrilinosWrappers::MPI::BlockVector  rhs;
    CellBlockInverse                            schur_inverse;

    /**
     * s = eta_ref / h: makes the continuity rows as large as the momentum
     * rows, so that the residual of the solver weighs both alike.
     */
    double pressure_scaling = 1;

    /**
     * gamma of the augmented Lagrangian A + gamma B^T W^{-1} B (W: the
     * 1/eta-weighted pressure mass matrix); 0 for none.
     */
    double augmentation = 0;

    /**
     * Whether schur_inverse holds the inverses of the cells' own Schur
     * complements B_K A_K^+ B_K^T (true) or of s^2 M_p(1/eta_K) (false).
     */
    bool cell_schur_complement = true;

    /**
     * Changes whenever the matrix does (a new assembly of it, or reinit);
     * an assembly that keeps the matrix (StokesAssembler) keeps it.
     */
    std::uint64_t matrix_version = 0;

    /**
     * The AMG preconditioner of the velocity block, built by the solver for
     * the matrix of version amg_version and kept while the matrix is; reset
     * by reinit before the matrix it refers to goes.
     */
    std::unique_ptr<dealii::TrilinosWrappers::PreconditionAMG> velocity_amg;
    std::uint64_t                                              amg_version = 0;

    /**
     * With 'Velocity preconditioner = geometric multigrid': the V-cycle in
     * place of velocity_amg; the assembler gives it the cells' matrices, the
     * solver builds it for the matrix of version amg_version, reinit()
     * gives it the new DoFs. nullptr: AMG.
     */
    std::unique_ptr<VelocityMultigrid<dim>> multigrid;
  };
} // namespace strata::Stokes

#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/base/types.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <vector>

namespace strata::Stokes
{
  /**
   * A block-diagonal operator with one small dense block per cell, applied to
   * the locally owned part of a distributed vector. It holds the exact
   * inverse of the Schur complement approximation (the cells' own Schur
   * complements, or the viscosity-weighted pressure mass matrix), which is
   * block diagonal because the pressure is discontinuous (every pressure DoF
   * belongs to exactly one locally owned cell).
   */
  class CellBlockInverse
  {
  public:
    /** Forget all blocks; @p owned is the owned index set of the vector. */
    void
    reinit(const dealii::IndexSet &owned);

    /** Add the inverse of @p block for the global DoFs @p dofs. */
    void
    add_inverse_of(const std::vector<dealii::types::global_dof_index> &dofs,
                   dealii::FullMatrix<double>                          block);

    /** dst = blockdiag^{-1} src (owned entries). */
    void
    vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
          const dealii::TrilinosWrappers::MPI::Vector &src) const;

  private:
    dealii::IndexSet          owned;
    std::vector<unsigned int> local_index; // into the owned range
    std::vector<unsigned int> offset{0};   // block starts in local_index
    std::vector<double>       entries;     // row-major blocks
  };
} // namespace strata::Stokes

#pragma once

#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>
#include <strata/fe/stokes_dofs.h>

namespace strata::Stokes
{
  /**
   * The constant pressure mode. When no boundary is open, the pressure is
   * determined up to a constant: the vector c of the constant function 1 in
   * the (discontinuous) pressure space spans the null space of B^T.
   *
   * This class removes that mode from right-hand sides (which makes the
   * singular system consistent), filters it out of Krylov vectors, and
   * normalises a pressure to zero mean over the domain.
   */
  template <int dim>
  class PressureNullSpace
  {
  public:
    PressureNullSpace(const FE::StokesDofs<dim> &dofs, const dealii::Mapping<dim> &mapping);

    /**
     * Remove the component of @p v along c (Euclidean projection). Returns
     * the size of the removed part relative to the norm of @p v before.
     */
    double
    filter(dealii::TrilinosWrappers::MPI::Vector &v) const;

    /** Subtract the mean value over the domain from the pressure @p p. */
    void
    normalise(dealii::TrilinosWrappers::MPI::Vector &p) const;

    /** The mean value over the domain of the pressure @p p. */
    double
    mean(const dealii::TrilinosWrappers::MPI::Vector &p) const;

  private:
    dealii::TrilinosWrappers::MPI::Vector constant_mode; // c
    dealii::TrilinosWrappers::MPI::Vector integrals;     // int_K psi_i
    double                                volume = 0;
  };
} // namespace strata::Stokes

#pragma once

#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <functional>
#include <string>

namespace strata::FE
{
  /** Where a solution first has a NaN or Inf value (the same on all ranks). */
  template <int dim>
  struct NonFinite
  {
    bool found = false;
    /** The vector component of the bad value. */
    unsigned int component = 0;
    /** Centre of the cell that holds it (lowest rank that has one). */
    dealii::Point<dim> location;
  };

  /**
   * Look for NaN or Inf in the DoF values of @p solution (ghosted) on the
   * locally owned cells of @p dof_handler. Collective.
   */
  template <int dim, typename VectorType>
  NonFinite<dim>
  find_non_finite(const dealii::DoFHandler<dim> &dof_handler, const VectorType &solution);
} // namespace strata::FE

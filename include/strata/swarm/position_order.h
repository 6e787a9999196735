#pragma once

#include <deal.II/base/point.h>

namespace strata::Swarm
{
  /**
   * Lexicographic order of positions (x, then y, then z). Particles are
   * visited in this order wherever a result could depend on the order,
   * because the order in which deal.II stores the particles of a cell
   * differs with the number of ranks; ties happen only for equal
   * positions.
   */
  template <int dim>
  inline bool
  lexicographically_before(const dealii::Point<dim> &a, const dealii::Point<dim> &b)
  {
    for (unsigned int d = 0; d < dim; ++d)
      if (a[d] != b[d])
        return a[d] < b[d];
    return false;
  }
} // namespace strata::Swarm

#pragma once

#include <array>
#include <cmath>
#include <deal.II/base/point.h>

namespace strata::FE
{
  /**
   * A node's coordinates rounded to 1e-9: the key that matches the nodes of
   * nested meshes when a file of nodal values from one run is read by
   * another.
   */
  template <int dim>
  std::array<long long, dim>
  node_key(const dealii::Point<dim> &x)
  {
    std::array<long long, dim> k;
    for (unsigned int d = 0; d < dim; ++d)
      k[d] = std::llround(x[d] * 1e9);
    return k;
  }
} // namespace strata::FE

#pragma once

#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>
#include <functional>
#include <vector>

namespace strata::FE
{
  /**
   * A scalar field evaluated at unit-cell points of one cell, as the
   * integration points of the Stokes assembly and the history update need
   * it (the temperature); empty when the scene has no such field. A
   * callback, so that the modules that read the field need not know the one
   * that solves for it.
   */
  template <int dim>
  using FieldAt =
    std::function<void(const typename dealii::Triangulation<dim>::active_cell_iterator &,
                       const std::vector<dealii::Point<dim>> &,
                       std::vector<double> &)>;
} // namespace strata::FE

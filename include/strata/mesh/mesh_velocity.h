#pragma once

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/tria.h>
#include <functional>
#include <vector>

namespace strata::Mesh
{
  /**
   * The velocity of a moving mesh at unit-cell points of one cell (moving
   * box faces, a free surface), which the temperature's advection
   * subtracts from the flow's (doc/method.md section 7, "The temperature
   * on a moving mesh"); empty when the mesh does not move. A callback, so
   * that the module that reads it need not know the one that moves the
   * mesh.
   */
  template <int dim>
  using VelocityAt =
    std::function<void(const typename dealii::Triangulation<dim>::active_cell_iterator &,
                       const std::vector<dealii::Point<dim>> &,
                       std::vector<dealii::Tensor<1, dim>> &)>;

  /**
   * The d-linear interpolation of values at the vertices of a cell (in
   * deal.II's vertex order) at unit-cell points @p unit: exact for a field
   * that is d-linear on the cell, as the velocity of a mesh whose vertices
   * move is on a cell of the Q1 geometry.
   */
  template <int dim>
  void
  interpolate_vertex_values(const std::vector<dealii::Tensor<1, dim>> &at_vertices,
                            const std::vector<dealii::Point<dim>>     &unit,
                            std::vector<dealii::Tensor<1, dim>>       &values)
  {
    values.resize(unit.size());
    for (unsigned int q = 0; q < unit.size(); ++q)
    {
      values[q] = dealii::Tensor<1, dim>();
      for (unsigned int v = 0; v < at_vertices.size(); ++v)
        values[q] +=
          dealii::GeometryInfo<dim>::d_linear_shape_function(unit[q], v) * at_vertices[v];
    }
  }
} // namespace strata::Mesh

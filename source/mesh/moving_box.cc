#include <strata/mesh/moving_box.h>

namespace strata::Mesh
{
  template <int dim>
  MovingBox<dim>::MovingBox(const BoxParameters                       &box,
                            std::vector<std::function<double(double)>> outward_velocity)
      : velocity(std::move(outward_velocity))
  {
    std::tie(original_lower, original_upper) = box_corners<dim>(box);
    current_lower                            = original_lower;
    current_upper                            = original_upper;
  }

  template <int dim>
  bool
  MovingBox<dim>::moves() const
  {
    for (const auto &v : velocity)
      if (v)
        return true;
    return false;
  }

  template <int dim>
  std::pair<dealii::Point<dim>, dealii::Point<dim>>
  MovingBox<dim>::next(const double time, const double dt) const
  {
    dealii::Point<dim> lower = current_lower, upper = current_upper;
    const double       midpoint = time + 0.5 * dt;
    for (unsigned int d = 0; d < dim; ++d)
    {
      if (velocity[2 * d])
        lower[d] -= dt * velocity[2 * d](midpoint);
      if (velocity[2 * d + 1])
        upper[d] += dt * velocity[2 * d + 1](midpoint);
    }
    return {lower, upper};
  }

  template <int dim>
  void
  MovingBox<dim>::map_vertices(dealii::parallel::distributed::Triangulation<dim> &tria,
                               const dealii::Point<dim>                          &from_lower,
                               const dealii::Point<dim>                          &from_upper,
                               const dealii::Point<dim>                          &to_lower,
                               const dealii::Point<dim>                          &to_upper)
  {
    std::vector<bool> moved(tria.n_vertices(), false);
    for (const auto &cell : tria.active_cell_iterators())
      for (unsigned int v = 0; v < cell->n_vertices(); ++v)
      {
        const unsigned int index = cell->vertex_index(v);
        if (moved[index])
          continue;
        dealii::Point<dim> &x = cell->vertex(v);
        for (unsigned int d = 0; d < dim; ++d)
          x[d] = to_lower[d] + (x[d] - from_lower[d]) * (to_upper[d] - to_lower[d]) /
                                 (from_upper[d] - from_lower[d]);
        moved[index] = true;
      }
  }

  template <int dim>
  void
  MovingBox<dim>::move_to(dealii::parallel::distributed::Triangulation<dim> &tria,
                          const dealii::Point<dim>                          &lower,
                          const dealii::Point<dim>                          &upper)
  {
    map_vertices(tria, current_lower, current_upper, lower, upper);
    current_lower = lower;
    current_upper = upper;
    // Whatever caches the cells' geometry listens to this signal.
    tria.signals.mesh_movement();
  }

  template class MovingBox<2>;
  template class MovingBox<3>;
} // namespace strata::Mesh

#include <strata/mesh/mesh_velocity.h>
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
  std::function<dealii::Tensor<1, dim>(const dealii::Point<dim> &)>
  MovingBox<dim>::point_velocity(const double time, const double dt) const
  {
    if (!moves())
      return {};
    // A point x of the box goes to to_lower + (x - lower) (to_upper -
    // to_lower) / (upper - lower), component by component; with dt = 0
    // the faces' velocities at @p time.
    dealii::Tensor<1, dim> shift, stretch;
    const auto [to_lower, to_upper] = next(time, dt);
    for (unsigned int d = 0; d < dim; ++d)
    {
      const double side = current_upper[d] - current_lower[d];
      if (dt > 0)
      {
        stretch[d] = ((to_upper[d] - to_lower[d]) / side - 1) / dt;
        shift[d]   = (to_lower[d] - current_lower[d]) / dt;
        continue;
      }
      const double out_lower = velocity[2 * d] ? velocity[2 * d](time) : 0.;
      const double out_upper = velocity[2 * d + 1] ? velocity[2 * d + 1](time) : 0.;
      stretch[d]             = (out_lower + out_upper) / side;
      shift[d]               = -out_lower;
    }
    return [shift, stretch, lower = current_lower](const dealii::Point<dim> &x)
    {
      dealii::Tensor<1, dim> w;
      for (unsigned int d = 0; d < dim; ++d)
        w[d] = shift[d] + stretch[d] * (x[d] - lower[d]);
      return w;
    };
  }

  template <int dim>
  VelocityAt<dim>
  MovingBox<dim>::mesh_velocity(const double time, const double dt) const
  {
    const auto velocity = point_velocity(time, dt);
    if (!velocity)
      return {};
    return [velocity](const auto &cell, const auto &unit, auto &w)
    {
      std::vector<dealii::Tensor<1, dim>> at_vertices(cell->n_vertices());
      for (unsigned int v = 0; v < cell->n_vertices(); ++v)
        at_vertices[v] = velocity(cell->vertex(v));
      interpolate_vertex_values(at_vertices, unit, w);
    };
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

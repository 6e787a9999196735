#include <cmath>
#include <strata/core/input_error.h>
#include <strata/mesh/box.h>
#include <strata/scenes/moving_faces.h>

namespace strata::Scenes
{
  /**
   * The outward velocity of each face with a prescribed normal velocity
   * (such faces move, and the mesh follows), checked to be uniform over
   * the face.
   */
  template <int dim>
  std::vector<std::function<double(double)>>
  moving_face_velocities(const Scene<dim>          &scene,
                         const Mesh::BoxParameters &box,
                         const Core::PrmReader     &reader)
  {
    const auto [lower, upper] = Mesh::box_corners<dim>(box);
    std::vector<std::function<double(double)>> velocity(2 * dim);
    for (unsigned int id = 0; id < 2 * dim; ++id)
    {
      if (scene.boundary.kind[id] != FE::BoundaryKind::normal_velocity)
        continue;
      const unsigned int normal = id / 2;
      auto               f      = scene.boundary.function[id];
      // The face centre and corners.
      std::vector<dealii::Point<dim>> points(1, 0.5 * (lower + upper));
      for (unsigned int c = 0; c < (1u << dim); ++c)
      {
        dealii::Point<dim> x;
        for (unsigned int d = 0; d < dim; ++d)
          x[d] = ((c >> d) & 1) ? upper[d] : lower[d];
        points.push_back(x);
      }
      for (auto &x : points)
        x[normal] = (id % 2 == 0) ? lower[normal] : upper[normal];
      f->set_time(0);
      const double v0 = f->value(points[0]);
      for (const auto &x : points)
        if (std::abs(f->value(x) - v0) > 1e-12 * (1 + std::abs(v0)))
          Core::throw_input_error(
            reader,
            "Boundary conditions/" + Mesh::face_key(id, dim) + " velocity",
            "must be uniform over the face: a face with a prescribed normal "
            "velocity moves, and the mesh follows it as a box (use 'velocity' "
            "for in- or outflow through a fixed face)");
      const dealii::Point<dim> centre = points[0];
      velocity[id]                    = [f, centre](const double t)
      {
        f->set_time(t);
        return f->value(centre);
      };
    }
    return velocity;
  }

  template std::vector<std::function<double(double)>>
  moving_face_velocities<2>(const Scene<2> &, const Mesh::BoxParameters &, const Core::PrmReader &);
  template std::vector<std::function<double(double)>>
  moving_face_velocities<3>(const Scene<3> &, const Mesh::BoxParameters &, const Core::PrmReader &);
} // namespace strata::Scenes

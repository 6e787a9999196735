#pragma once

#include <functional>
#include <strata/core/prm_reader.h>
#include <strata/mesh/box.h>
#include <strata/scenes/scene.h>
#include <vector>

namespace strata::Scenes
{
  /**
   * The outward velocity, as a function of time, of each face of the box
   * (by boundary id) with a prescribed normal velocity; empty for the other
   * faces. Such faces move and the mesh follows them as a box
   * (Mesh::MovingBox), so the velocity must be uniform over the face: an
   * InputError naming the face's velocity parameter otherwise.
   */
  template <int dim>
  std::vector<std::function<double(double)>>
  moving_face_velocities(const Scene<dim>          &scene,
                         const Mesh::BoxParameters &box,
                         const Core::PrmReader     &reader);
} // namespace strata::Scenes

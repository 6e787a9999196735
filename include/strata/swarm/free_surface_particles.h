#pragma once

#include <strata/swarm/particle_set.h>
#include <vector>

namespace strata::Swarm
{
  /**
   * After a free surface moved (Mesh::FreeSurface): the particles of the
   * cells on the surface that the step carried above it are put back just
   * under it, in their cell: the unit-cell coordinate normal to the
   * surface face to 1 - 1e-10 and, where the particle also left the cell
   * sideways, the others into [0, 1]. The particles move with the
   * Runge-Kutta velocity, the surface with that of its vertices, so a
   * particle at the surface may end a step a little above it; this keeps
   * it instead of losing it (doc/free-surface.md). Returns the number put
   * back on this rank. Before the particles are sorted into their cells.
   */
  template <int dim>
  unsigned long
  keep_below_free_surface(ParticleSet<dim> &swarm, const std::vector<bool> &surface_faces);
} // namespace strata::Swarm

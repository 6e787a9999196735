#include <algorithm>
#include <cmath>
#include <deal.II/fe/mapping.h>
#include <strata/swarm/free_surface_particles.h>

namespace strata::Swarm
{
  template <int dim>
  unsigned long
  keep_below_free_surface(ParticleSet<dim> &swarm, const std::vector<bool> &surface_faces)
  {
    const auto   &mapping  = swarm.mapping();
    auto         &handler  = swarm.handler();
    const double  inside   = 1e-10;
    unsigned long returned = 0;
    for (const auto &cell : swarm.triangulation().active_cell_iterators())
    {
      if (!cell->is_locally_owned() || !cell->at_boundary())
        continue;
      for (const unsigned int f : cell->face_indices())
      {
        const auto face = cell->face(f);
        if (!face->at_boundary() || face->boundary_id() >= surface_faces.size() ||
            !surface_faces[face->boundary_id()])
          continue;
        // Face f of a box cell is normal to the unit-cell direction f / 2,
        // on its upper side for odd f.
        const unsigned int normal = f / 2;
        const bool         upper  = f % 2 == 1;
        for (auto p : handler.particles_in_cell(cell))
        {
          dealii::Point<dim> unit;
          try
          {
            unit = mapping.transform_real_to_unit_cell(cell, p.get_location());
          }
          catch (const typename dealii::Mapping<dim>::ExcTransformationFailed &)
          {
            continue;
          }
          const bool above = upper ? unit[normal] > 1 : unit[normal] < 0;
          if (!above || !std::isfinite(unit[normal]))
            continue;
          unit[normal] = upper ? 1 - inside : inside;
          for (unsigned int d = 0; d < dim; ++d)
            if (d != normal)
              unit[d] = std::clamp(unit[d], inside, 1 - inside);
          p.set_location(mapping.transform_unit_to_real_cell(cell, unit));
          p.set_reference_location(unit);
          ++returned;
        }
      }
    }
    return returned;
  }

  template unsigned long
  keep_below_free_surface<2>(ParticleSet<2> &, const std::vector<bool> &);
  template unsigned long
  keep_below_free_surface<3>(ParticleSet<3> &, const std::vector<bool> &);
} // namespace strata::Swarm

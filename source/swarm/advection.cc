#include <algorithm>
#include <cmath>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>
#include <limits>
#include <strata/swarm/advection.h>

namespace strata::Swarm
{
  namespace
  {
    /** Whether @p cell is a box with faces normal to the axes (to
     * round-off): then a multilinear map is x = lower + xi * (upper - lower)
     * per direction. */
    template <int dim, typename Cell>
    bool
    axis_aligned_box(const Cell &cell, dealii::Point<dim> &lower, dealii::Point<dim> &upper)
    {
      constexpr unsigned int n = dealii::GeometryInfo<dim>::vertices_per_cell;
      lower                    = cell->vertex(0);
      upper                    = cell->vertex(n - 1);
      const double tolerance   = 1e-12 * lower.distance(upper);
      for (unsigned int v = 1; v < n - 1; ++v)
      {
        const dealii::Point<dim> &y = cell->vertex(v);
        for (unsigned int d = 0; d < dim; ++d)
          if (std::abs(y[d] - ((v >> d) & 1 ? upper[d] : lower[d])) > tolerance)
            return false;
      }
      return true;
    }
  } // namespace

  template <int dim>
  void
  Advector<dim>::to_unit_cell(const cell_iterator                        &cell,
                              dealii::ArrayView<const dealii::Point<dim>> points,
                              dealii::ArrayView<dealii::Point<dim>>       unit_points) const
  {
    dealii::Point<dim> lower, upper;
    if (multilinear && axis_aligned_box<dim>(cell, lower, upper))
    {
      for (unsigned int i = 0; i < points.size(); ++i)
        for (unsigned int d = 0; d < dim; ++d)
          unit_points[i][d] = (points[i][d] - lower[d]) / (upper[d] - lower[d]);
      return;
    }
    mapping.transform_points_real_to_unit_cell(cell, points, unit_points);
  }

  template <int dim>
  Advector<dim>::Advector(const dealii::Mapping<dim>    &mapping,
                          const dealii::DoFHandler<dim> &dof_handler,
                          std::vector<bool>              open_faces)
      : mapping(mapping)
      , dof_handler(dof_handler)
      , velocity(mapping, dof_handler.get_fe())
      , cache(std::make_unique<dealii::GridTools::Cache<dim, dim>>(dof_handler.get_triangulation(),
                                                                   mapping))
      , open(std::move(open_faces))
  {
    const auto *q = dynamic_cast<const dealii::MappingQ<dim> *>(&mapping);
    multilinear   = q != nullptr && q->get_degree() == 1;
    // The cache follows refinement by itself, but not moved vertices.
    mesh_moved = dof_handler.get_triangulation().signals.mesh_movement.connect(
      [this] { cache->mark_for_update(); });
  }

  template <int dim>
  Advector<dim>::~Advector() = default;

  template <int dim>
  std::pair<typename Advector<dim>::cell_iterator, dealii::Point<dim>>
  Advector<dim>::locate(const cell_iterator      &cell,
                        const dealii::Point<dim> &point,
                        dealii::Point<dim>        unit) const
  {
    // A stage point outside the box (beyond a face, as near a face that
    // moves outwards) takes the velocity at the nearest point of the box.
    // Clamped first: a search for a point outside the mesh fails only after
    // visiting many cells (hundreds of microseconds in 3D).
    dealii::Point<dim> x = point;
    for (unsigned int d = 0; d < dim; ++d)
      x[d] = std::clamp(x[d], box_lower[d], box_upper[d]);
    if (x != point)
    {
      to_unit_cell(cell,
                   dealii::ArrayView<const dealii::Point<dim>>(&x, 1),
                   dealii::ArrayView<dealii::Point<dim>>(&unit, 1));
      if (std::isfinite(unit[0]) && dealii::GeometryInfo<dim>::is_inside_unit_cell(unit, 1e-12))
        return {cell, unit};
    }
    const auto search =
      [&](const dealii::Point<dim> &y, std::pair<cell_iterator, dealii::Point<dim>> &result)
    {
      try
      {
        const auto found = dealii::GridTools::find_active_cell_around_point(*cache, y, cell);
        if (found.first.state() != dealii::IteratorState::valid || found.first->is_artificial())
          return false;
        result = {cell_iterator(&dof_handler.get_triangulation(),
                                found.first->level(),
                                found.first->index(),
                                &dof_handler),
                  found.second};
        return true;
      }
      catch (const std::exception &)
      {
        return false; // not found
      }
    };
    // Most stage points that leave the cell are a face, edge or corner
    // neighbour away: walk across the face of the largest excursion, at
    // most 2 dim times, before the general search (which costs about a
    // millisecond in 3D on a mesh that moved, where its caches are rebuilt).
    // Across a refined neighbour, into its child on that face that the point
    // is least outside of.
    const auto excursion = [](const dealii::Point<dim> &xi)
    {
      double e = 0;
      for (unsigned int d = 0; d < dim; ++d)
        e = std::max(e, std::max(-xi[d], xi[d] - 1));
      return e;
    };
    cell_iterator      current = cell;
    dealii::Point<dim> xi      = unit;
    for (unsigned int walk = 0; walk < 2 * dim && std::isfinite(xi[0]); ++walk)
    {
      if (dealii::GeometryInfo<dim>::is_inside_unit_cell(xi, 1e-12))
        return {current, xi};
      unsigned int direction = 0;
      for (unsigned int d = 1; d < dim; ++d)
        if (std::max(-xi[d], xi[d] - 1) > std::max(-xi[direction], xi[direction] - 1))
          direction = d;
      const unsigned int face = 2 * direction + (xi[direction] > 1 ? 1 : 0);
      if (current->at_boundary(face))
        break;
      // The neighbour, or its children on that face; no allocation.
      const cell_iterator from     = current;
      double              best     = std::numeric_limits<double>::infinity();
      const auto          consider = [&](const cell_iterator &candidate)
      {
        if (candidate->is_artificial())
          return;
        dealii::Point<dim> eta;
        to_unit_cell(candidate,
                     dealii::ArrayView<const dealii::Point<dim>>(&x, 1),
                     dealii::ArrayView<dealii::Point<dim>>(&eta, 1));
        if (std::isfinite(eta[0]) && excursion(eta) < best)
        {
          best    = excursion(eta);
          current = candidate;
          xi      = eta;
        }
      };
      if (from->neighbor(face)->is_active())
        consider(from->neighbor(face));
      else
        for (unsigned int c = 0; c < from->face(face)->n_children(); ++c)
          consider(from->neighbor_child_on_subface(face, c));
      if (!(best < std::numeric_limits<double>::infinity()))
        break;
    }
    std::pair<cell_iterator, dealii::Point<dim>> result;
    if (search(x, result))
      return result;
    // Beyond the ghost layer: the nearest point of the particle's own cell.
    const bool inverted = std::isfinite(unit[0]);
    for (unsigned int d = 0; d < dim; ++d)
      unit[d] = inverted ? std::clamp(unit[d], 0., 1.) : 0.5;
    return {cell, unit};
  }

  template <int dim>
  void
  Advector<dim>::evaluate(const cell_iterator                              &cell,
                          const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                          const std::vector<dealii::Point<dim>>            *known,
                          const bool                                        gradients)
  {
    // Unit-cell coordinates in the particle's cell (not finite where the
    // mapping cannot invert); the points inside are evaluated together, the
    // others one by one in the cell that holds them.
    const unsigned int n = x.size();
    unit.resize(n);
    if (known)
      std::copy(known->begin(), known->end(), unit.begin());
    else
      to_unit_cell(cell, dealii::make_array_view(x), dealii::make_array_view(unit));
    inside_unit.clear();
    inside.clear();
    outside.clear();
    for (unsigned int i = 0; i < n; ++i)
    {
      const auto &xi = unit[i];
      if (std::isfinite(xi[0]) && dealii::GeometryInfo<dim>::is_inside_unit_cell(xi, 1e-12))
      {
        inside_unit.push_back(xi);
        inside.push_back(i);
      }
      else
        outside.push_back(i);
    }
    if (!inside.empty())
    {
      velocity.evaluate(cell, dealii::make_array_view(inside_unit), solution, gradients);
      for (unsigned int q = 0; q < inside.size(); ++q)
      {
        u[inside[q]] = velocity.value(q);
        if (gradients)
          grad_u[inside[q]] = velocity.gradient(q);
      }
    }
    for (const unsigned int i : outside)
    {
      const auto [c, xi] = locate(cell, x[i], unit[i]);
      velocity.evaluate(c,
                        dealii::ArrayView<const dealii::Point<dim>>(&xi, 1),
                        solution,
                        gradients);
      u[i] = velocity.value(0);
      if (gradients)
        grad_u[i] = velocity.gradient(0);
    }
  }

  template <int dim>
  void
  Advector<dim>::advect(ParticleSet<dim>         &swarm,
                        StageVelocity            &velocity_in_time,
                        const double              dt,
                        const dealii::Point<dim> &mesh_lower,
                        const dealii::Point<dim> &mesh_upper,
                        const dealii::Point<dim> &lower,
                        const dealii::Point<dim> &upper)
  {
    auto       &handler = swarm.handler();
    const auto &layout  = swarm.layout();
    box_lower           = mesh_lower;
    box_upper           = mesh_upper;

    // Cell by cell: the stages of a particle need the velocity only, not
    // other particles, so the scratch arrays hold one cell's particles (no
    // arrays over all particles of the rank: doc/memory.md).
    const bool gradients = layout.deformation.present();
    const auto scheme    = swarm.parameters().advection;
    // A stage at x0 + h k lies at the time h into the step.
    velocity_in_time.prepare(scheme == AdvectionScheme::euler ? std::vector<double>{} :
                             scheme == AdvectionScheme::rk2   ? std::vector<double>{0.5 * dt} :
                                                                std::vector<double>{0.5 * dt, dt});
    for (const auto &cell : dof_handler.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      const auto range = handler.particles_in_cell(cell);
      if (range.begin() == range.end())
        continue;
      particles.clear();
      x0.clear();
      xi0.clear();
      for (auto p = range.begin(); p != range.end(); ++p)
      {
        particles.push_back(p);
        x0.push_back(p->get_location());
        xi0.push_back(p->get_reference_location());
      }
      const unsigned int n = particles.size();
      u.resize(n);
      grad_u.resize(gradients ? n : 0);
      x.resize(n);
      step.resize(n);

      const auto stage = [&](const double h, const bool at_start)
      {
        for (unsigned int i = 0; i < n; ++i)
          x[i] = at_start ? x0[i] : x0[i] + h * k[i];
        evaluate(cell, velocity_in_time.at(h), at_start ? &xi0 : nullptr, gradients);
      };
      switch (scheme)
      {
        case AdvectionScheme::euler:
          stage(0, true);
          step = u;
          break;
        case AdvectionScheme::rk2:
          stage(0, true);
          k = u;
          stage(0.5 * dt, false);
          step = u;
          break;
        case AdvectionScheme::rk4:
        {
          stage(0, true);
          k = u;
          for (unsigned int i = 0; i < n; ++i)
            step[i] = u[i] / 6.;
          const double h[3] = {0.5 * dt, 0.5 * dt, dt}, w[3] = {1. / 3, 1. / 3, 1. / 6};
          for (unsigned int s = 0; s < 3; ++s)
          {
            stage(h[s], false);
            k = u;
            for (unsigned int i = 0; i < n; ++i)
              step[i] += w[s] * u[i];
          }
          break;
        }
      }

      for (unsigned int i = 0; i < n; ++i)
      {
        dealii::Point<dim> y = x0[i] + dt * step[i];
        for (unsigned int d = 0; d < dim; ++d)
        {
          // Closed faces keep particles a hair inside the box.
          const double margin = 1e-10 * (upper[d] - lower[d]);
          if (y[d] < lower[d] && !open[2 * d])
            y[d] = lower[d] + margin;
          if (y[d] > upper[d] && !open[2 * d + 1])
            y[d] = upper[d] - margin;
        }
        particles[i]->set_location(y);
        if (gradients)
        {
          auto                   props = particles[i]->get_properties();
          dealii::Tensor<2, dim> F;
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = 0; b < dim; ++b)
              F[a][b] = props[layout.deformation.first + a * dim + b];
          const dealii::Tensor<2, dim> G = F + dt * grad_u[i] * F;
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = 0; b < dim; ++b)
              props[layout.deformation.first + a * dim + b] = G[a][b];
        }
      }
    }
  }

  template class Advector<2>;
  template class Advector<3>;
} // namespace strata::Swarm

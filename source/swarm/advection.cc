#include <strata/swarm/advection.h>

namespace strata::Swarm
{
  template <int dim>
  Advector<dim>::Advector(const dealii::DoFHandler<dim> &dof_handler, std::vector<bool> open_faces)
      : dof_handler(dof_handler)
      , shapes(dof_handler.get_fe())
      , open(std::move(open_faces))
      , values(dof_handler.get_fe().n_dofs_per_cell())
  {
  }

  template <int dim>
  void
  Advector<dim>::evaluate(const cell_iterator                              &cell,
                          const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                          const unsigned int                                first,
                          const unsigned int                                last,
                          const std::vector<dealii::Point<dim>>            *known)
  {
    // Points inside the cell are evaluated together; the others one by one
    // in the cell that holds them.
    std::vector<dealii::Point<dim>> reference;
    std::vector<unsigned int>       inside, outside;
    for (unsigned int i = first; i < last; ++i)
    {
      const auto xi = known ? (*known)[i] : FE::VelocityShapes<dim>::reference_point(cell, x[i]);
      if (dealii::GeometryInfo<dim>::is_inside_unit_cell(xi, 1e-12))
      {
        reference.push_back(xi);
        inside.push_back(i);
      }
      else
        outside.push_back(i);
    }
    if (!inside.empty())
    {
      shapes.reinit(cell, reference);
      cell->get_dof_values(solution, values.begin(), values.end());
      for (unsigned int q = 0; q < inside.size(); ++q)
      {
        u[inside[q]]      = shapes.velocity(q, values);
        grad_u[inside[q]] = shapes.velocity_gradient(q, values);
      }
    }
    for (const unsigned int i : outside)
    {
      // Walk across faces towards the point (it is at most a cell away
      // for Courant numbers below 1); at the boundary, clamp.
      cell_iterator      c  = cell;
      dealii::Point<dim> xi = FE::VelocityShapes<dim>::reference_point(c, x[i]);
      for (unsigned int hop = 0; hop < 4; ++hop)
      {
        if (dealii::GeometryInfo<dim>::is_inside_unit_cell(xi, 1e-12))
          break;
        unsigned int direction = 0;
        double       worst     = 0;
        for (unsigned int d = 0; d < dim; ++d)
        {
          const double violation = std::max(-xi[d], xi[d] - 1);
          if (violation > worst)
          {
            worst     = violation;
            direction = d;
          }
        }
        const unsigned int face = 2 * direction + (xi[direction] > 1 ? 1 : 0);
        if (c->at_boundary(face) || c->neighbor(face)->is_artificial() ||
            c->neighbor(face)->has_children())
        {
          xi[direction] = std::clamp(xi[direction], 0., 1.);
          continue;
        }
        c  = c->neighbor(face);
        xi = FE::VelocityShapes<dim>::reference_point(c, x[i]);
      }
      for (unsigned int d = 0; d < dim; ++d)
        xi[d] = std::clamp(xi[d], 0., 1.);
      shapes.reinit(c, {xi});
      c->get_dof_values(solution, values.begin(), values.end());
      u[i]      = shapes.velocity(0, values);
      grad_u[i] = shapes.velocity_gradient(0, values);
    }
  }

  template <int dim>
  void
  Advector<dim>::advect(ParticleSet<dim>                                 &swarm,
                        const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                        const double                                      dt,
                        const dealii::Point<dim>                         &lower,
                        const dealii::Point<dim>                         &upper)
  {
    auto       &handler = swarm.handler();
    const auto &layout  = swarm.layout();

    // The particles of this rank in cell order, with their cells.
    std::vector<cell_iterator>                                                       cells;
    std::vector<unsigned int>                                                        start{0};
    std::vector<typename dealii::Particles::ParticleHandler<dim>::particle_iterator> particles;
    std::vector<dealii::Point<dim>>                                                  x0, xi0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const auto range = handler.particles_in_cell(cell);
        if (range.begin() == range.end())
          continue;
        for (auto p = range.begin(); p != range.end(); ++p)
        {
          particles.push_back(p);
          x0.push_back(p->get_location());
          xi0.push_back(p->get_reference_location());
        }
        cells.push_back(cell);
        start.push_back(particles.size());
      }
    const unsigned int n = particles.size();
    u.resize(n);
    grad_u.resize(n);

    const auto stage = [&](const double h, const std::vector<dealii::Tensor<1, dim>> *k)
    {
      x.resize(n);
      for (unsigned int i = 0; i < n; ++i)
        x[i] = k ? x0[i] + h * (*k)[i] : x0[i];
      for (unsigned int c = 0; c < cells.size(); ++c)
        evaluate(cells[c], solution, start[c], start[c + 1], k ? nullptr : &xi0);
    };

    std::vector<dealii::Tensor<1, dim>> step(n), k;
    switch (swarm.parameters().advection)
    {
      case AdvectionScheme::euler:
        stage(0, nullptr);
        step = u;
        break;
      case AdvectionScheme::rk2:
        stage(0, nullptr);
        k = u;
        stage(0.5 * dt, &k);
        step = u;
        break;
      case AdvectionScheme::rk4:
      {
        stage(0, nullptr);
        k = u;
        for (unsigned int i = 0; i < n; ++i)
          step[i] = u[i] / 6.;
        const double h[3] = {0.5 * dt, 0.5 * dt, dt}, w[3] = {1. / 3, 1. / 3, 1. / 6};
        for (unsigned int s = 0; s < 3; ++s)
        {
          stage(h[s], &k);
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
      if (layout.deformation.present())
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

  template class Advector<2>;
  template class Advector<3>;
} // namespace strata::Swarm

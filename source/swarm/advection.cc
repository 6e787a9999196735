#include <strata/swarm/advection.h>

namespace strata::Swarm
{
  template <int dim>
  Advector<dim>::Advector(const dealii::DoFHandler<dim> &dof_handler,
                          std::vector<bool>              open_faces)
    : dof_handler(dof_handler)
    , shapes(dof_handler.get_fe())
    , open(std::move(open_faces))
  {}

  template <int dim>
  void
  Advector<dim>::for_each_particle(
    Swarm<dim>                                       &swarm,
    const dealii::TrilinosWrappers::MPI::BlockVector &solution,
    const std::function<void(typename dealii::Particles::ParticleHandler<dim>::particle_iterator &,
                             const dealii::Tensor<1, dim> &,
                             const dealii::Tensor<2, dim> &)> &action)
  {
    auto                           &handler = swarm.handler();
    std::vector<double>             values(dof_handler.get_fe().n_dofs_per_cell());
    std::vector<dealii::Point<dim>> reference;
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        const auto range = handler.particles_in_cell(cell);
        if (range.begin() == range.end())
          continue;
        reference.clear();
        for (const auto &p : range)
          reference.push_back(p.get_reference_location());
        shapes.reinit(cell, reference);
        cell->get_dof_values(solution, values.begin(), values.end());
        unsigned int q = 0;
        for (auto p = range.begin(); p != range.end(); ++p, ++q)
          action(p, shapes.velocity(q, values), shapes.velocity_gradient(q, values));
      }
  }

  template <int dim>
  void
  Advector<dim>::advect(Swarm<dim>                                       &swarm,
                        const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                        const double                                      dt,
                        const dealii::Point<dim>                         &lower,
                        const dealii::Point<dim>                         &upper)
  {
    const auto &layout = swarm.layout();
    // Keep points inside closed faces: a hair inside the box.
    const auto inside = [&](dealii::Point<dim> x) {
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double margin = 1e-10 * (upper[d] - lower[d]);
          if (x[d] < lower[d] && !open[2 * d])
            x[d] = lower[d] + margin;
          if (x[d] > upper[d] && !open[2 * d + 1])
            x[d] = upper[d] - margin;
        }
      return x;
    };
    const auto origin = [&](auto &p) {
      dealii::Point<dim> x;
      const auto         props = p->get_properties();
      for (unsigned int d = 0; d < dim; ++d)
        x[d] = props[layout.origin.first + d];
      return x;
    };
    const auto deform = [&](auto &p, const dealii::Tensor<2, dim> &L) {
      if (!layout.deformation.present())
        return;
      auto                   props = p->get_properties();
      dealii::Tensor<2, dim> F;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          F[i][j] = props[layout.deformation.first + i * dim + j];
      const dealii::Tensor<2, dim> G = F + dt * L * F;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          props[layout.deformation.first + i * dim + j] = G[i][j];
    };
    const auto store = [&](auto &p, const Slot &slot, const dealii::Tensor<1, dim> &v) {
      auto props = p->get_properties();
      for (unsigned int d = 0; d < dim; ++d)
        props[slot.first + d] = v[d];
    };

    switch (swarm.parameters().advection)
      {
        case AdvectionScheme::euler:
          for_each_particle(swarm, solution, [&](auto &p, const auto &u, const auto &L) {
            deform(p, L);
            p->set_location(inside(p->get_location() + dt * u));
          });
          swarm.sort();
          break;

        case AdvectionScheme::rk2:
          for_each_particle(swarm, solution, [&](auto &p, const auto &u, const auto &) {
            const auto x = p->get_location();
            store(p, layout.origin, x);
            p->set_location(inside(x + 0.5 * dt * u));
          });
          swarm.sort();
          for_each_particle(swarm, solution, [&](auto &p, const auto &u, const auto &L) {
            deform(p, L);
            p->set_location(inside(origin(p) + dt * u));
          });
          swarm.sort();
          break;

        case AdvectionScheme::rk4:
          {
            const double stage_step[3] = {0.5 * dt, 0.5 * dt, dt};
            const double stage_weight[3] = {1., 2., 2.};
            for (unsigned int stage = 0; stage < 3; ++stage)
              {
                for_each_particle(swarm, solution, [&](auto &p, const auto &u, const auto &) {
                  dealii::Tensor<1, dim> sum;
                  if (stage == 0)
                    store(p, layout.origin, p->get_location());
                  else
                    for (unsigned int d = 0; d < dim; ++d)
                      sum[d] = p->get_properties()[layout.stage_sum.first + d];
                  store(p, layout.stage_sum, sum + stage_weight[stage] * u);
                  p->set_location(inside(origin(p) + stage_step[stage] * u));
                });
                swarm.sort();
              }
            for_each_particle(swarm, solution, [&](auto &p, const auto &u, const auto &L) {
              dealii::Tensor<1, dim> sum;
              for (unsigned int d = 0; d < dim; ++d)
                sum[d] = p->get_properties()[layout.stage_sum.first + d];
              deform(p, L);
              p->set_location(inside(origin(p) + dt / 6. * (sum + u)));
            });
            swarm.sort();
            break;
          }
      }
  }

  template class Advector<2>;
  template class Advector<3>;
} // namespace strata::Swarm

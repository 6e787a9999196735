#include <chrono>
#include <deal.II/matrix_free/fe_point_evaluation.h>
#include <strata/swarm/floor_probe.h>
#include <vector>

namespace strata::Swarm
{
  template <int dim>
  FloorProbe<dim>::FloorProbe(const dealii::Triangulation<dim> &triangulation,
                              const dealii::Mapping<dim>       &mapping,
                              const unsigned int                n_properties)
      : mapping(mapping)
      , copy(triangulation, mapping, n_properties)
  {
  }

  template <int dim>
  FloorTimes
  FloorProbe<dim>::time_plain_step(const dealii::Particles::ParticleHandler<dim>    &particles,
                                   const dealii::DoFHandler<dim>                    &dof_handler,
                                   const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                                   const double                                      dt)
  {
    copy.copy_from(particles);

    const auto                         &fe = dof_handler.get_fe();
    dealii::FEPointEvaluation<dim, dim> velocity(mapping, fe, dealii::update_values, 0);
    std::vector<double>                 cell_dofs(fe.n_dofs_per_cell());
    std::vector<dealii::Point<dim>>     reference;
    FloorTimes                          times;
    const auto                          start = std::chrono::steady_clock::now();
    for (const auto &cell : dof_handler.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      const auto range = copy.particles_in_cell(cell);
      if (range.begin() == range.end())
        continue;
      reference.clear();
      for (const auto &p : range)
        reference.push_back(p.get_reference_location());
      cell->get_dof_values(solution, cell_dofs.begin(), cell_dofs.end());
      velocity.reinit(cell, reference);
      velocity.evaluate(cell_dofs, dealii::EvaluationFlags::values);
      unsigned int q = 0;
      for (auto &p : range)
        p.set_location(p.get_location() + dt * velocity.get_value(q++));
    }
    const auto moved = std::chrono::steady_clock::now();
    copy.sort_particles_into_subdomains_and_cells();
    const auto sorted   = std::chrono::steady_clock::now();
    times.euler_seconds = std::chrono::duration<double>(moved - start).count();
    times.sort_seconds  = std::chrono::duration<double>(sorted - moved).count();
    return times;
  }

  template class FloorProbe<2>;
  template class FloorProbe<3>;
} // namespace strata::Swarm

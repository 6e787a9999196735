#include <algorithm>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <strata/swarm/free_surface_particles.h>
#include <strata/swarm/lagrangian_points.h>

namespace strata::Swarm
{
  template <int dim>
  LagrangianPoints<dim>::LagrangianPoints(
    const dealii::parallel::distributed::Triangulation<dim> &triangulation,
    const dealii::Mapping<dim>                              &mapping,
    const dealii::DoFHandler<dim>                           &dof_handler,
    const SwarmParameters                                   &parameters,
    const unsigned int                                       n_gauss_1d,
    std::function<unsigned int(const dealii::Point<dim> &)>  layout,
    std::vector<bool>                                        open_faces,
    std::vector<bool>                                        surface_faces,
    PropertyLayout                                           properties,
    typename ParticleSet<dim>::Initializer                   initial_history)
      : layout(layout)
      , initial_history(std::move(initial_history))
      , dof_handler(dof_handler)
      , particles(triangulation, mapping, parameters, std::move(properties))
      , integration_points(std::make_unique<ParticlePoints<dim>>(particles,
                                                                 parameters.weights,
                                                                 n_gauss_1d,
                                                                 layout,
                                                                 parameters.mixed_weights))
      , advector(mapping, dof_handler, open_faces)
      , population(layout, open_faces)
      , surface_faces(std::move(surface_faces))
      , any_surface(std::find(this->surface_faces.begin(), this->surface_faces.end(), true) !=
                    this->surface_faces.end())
  {
  }

  template <int dim>
  Census
  LagrangianPoints<dim>::generate(const dealii::Point<dim> &lower, const dealii::Point<dim> &upper)
  {
    // Anew (after the initial adaptations: the layout is sampled on the
    // adapted mesh, not carried over from the coarse one).
    particles.handler().clear_particles();
    particles.generate(layout, initial_history);
    integration_points->reset_counters();
    integration_points->particles_changed();
    // A random layout can leave clustered cells that the weights cannot
    // integrate: the population control guarantees them from the start.
    const auto feasible = [this](const auto &cell)
    { return integration_points->weights_feasible(cell); };
    return population.apply(particles, feasible, lower, upper);
  }

  template <int dim>
  Census
  LagrangianPoints<dim>::move(StageVelocity               &velocity,
                              const double                 dt,
                              const dealii::Point<dim>    &mesh_lower,
                              const dealii::Point<dim>    &mesh_upper,
                              const dealii::Point<dim>    &lower,
                              const dealii::Point<dim>    &upper,
                              const std::function<void()> &move_mesh,
                              const std::function<void()> &change_mesh)
  {
    const MPI_Comm comm = particles.triangulation().get_communicator();
    FloorTimes     floor;
    if (particles.parameters().measure_floor)
    {
      if (!floor_probe)
        floor_probe =
          std::make_unique<FloorProbe<dim>>(particles.triangulation(),
                                            particles.mapping(),
                                            particles.handler().n_properties_per_particle());
      floor = floor_probe->time_plain_step(particles.handler(), dof_handler, velocity.at(0), dt);
    }
    dealii::Timer timer;
    particles.take_sort_seconds();
    // The fits of the feasibility tests count as weight fitting, the rest
    // of the population control as control.
    integration_points->reset_counters();
    integration_points->particles_changed();
    advector.advect(particles, velocity, dt, mesh_lower, mesh_upper, lower, upper);
    if (move_mesh)
    {
      move_mesh();
      integration_points->geometry_changed();
      if (any_surface)
        keep_below_free_surface(particles, surface_faces);
    }
    particles.sort();
    const double advect = timer.wall_time();
    const double sort   = particles.take_sort_seconds();
    // The population control below then serves the new cells (the
    // callback has told the integration points: their fits and moments of
    // the old cells are void).
    if (change_mesh)
      change_mesh();
    timer.restart();
    const auto feasible = [this](const auto &cell)
    { return integration_points->weights_feasible(cell); };
    Census census = population.apply(particles, feasible, lower, upper);
    census.control_seconds =
      dealii::Utilities::MPI::max(timer.wall_time() - integration_points->fit_seconds(), comm);
    census.advect_seconds = dealii::Utilities::MPI::max(advect - sort, comm);
    census.sort_seconds   = dealii::Utilities::MPI::max(sort, comm);
    if (particles.parameters().measure_floor)
    {
      census.floor_measured      = true;
      census.floor_euler_seconds = dealii::Utilities::MPI::max(floor.euler_seconds, comm);
      census.floor_sort_seconds  = dealii::Utilities::MPI::max(floor.sort_seconds, comm);
    }
    return census;
  }

  template <int dim>
  unsigned int
  LagrangianPoints<dim>::cell_weight(
    const typename dealii::Triangulation<dim>::cell_iterator &cell,
    const typename dealii::Triangulation<dim>::CellStatus     status) const
  {
    const double cost = 1000. * particles.parameters().particle_cost;
    unsigned int n    = 0;
    switch (status)
    {
      case dealii::Triangulation<dim>::CELL_PERSIST:
      case dealii::Triangulation<dim>::CELL_REFINE:
        n = particles.handler().n_particles_in_cell(cell);
        break;
      case dealii::Triangulation<dim>::CELL_COARSEN:
        for (const auto &child : cell->child_iterators())
          n += particles.handler().n_particles_in_cell(child);
        break;
      default:
        break;
    }
    return 1000 + static_cast<unsigned int>(cost * n);
  }

  template <int dim>
  void
  LagrangianPoints<dim>::warn_about_fallback_cells(const unsigned int step,
                                                   std::ostream      &out,
                                                   const bool         print) const
  {
    const MPI_Comm comm  = particles.triangulation().get_communicator();
    const auto    &local = integration_points->fallback_cells();
    const auto     n     = dealii::Utilities::MPI::sum(local.size(), comm);
    if (n == 0)
      return;
    const auto firsts =
      dealii::Utilities::MPI::all_gather(comm,
                                         local.empty() ?
                                           std::vector<dealii::Point<dim>>() :
                                           std::vector<dealii::Point<dim>>{local.front()});
    for (const auto &f : firsts)
      if (!f.empty())
      {
        if (print)
          out << "Warning: step " << step << ": " << n
              << " cell(s) had no particles at assembly (the first centred at " << f.front()
              << "); they were integrated with Gauss points and the initial material "
                 "layout. Raise 'Particles/Minimum particles per cell' or lower the "
                 "Courant number."
              << std::endl;
        break;
      }
  }

  template class LagrangianPoints<2>;
  template class LagrangianPoints<3>;
} // namespace strata::Swarm

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <functional>
#include <random>
#include <strata/swarm/particle_set.h>

namespace strata::Swarm
{
  template <int dim>
  ParticleSet<dim>::ParticleSet(
    const dealii::parallel::distributed::Triangulation<dim> &triangulation,
    const dealii::Mapping<dim>                              &mapping,
    const SwarmParameters                                   &parameters,
    PropertyLayout                                           layout)
      : prm(parameters)
      , tria(triangulation)
      , geometry(mapping)
      , property_layout(std::move(layout))
      , particles(triangulation, mapping, property_layout.n_properties())
  {
    rank    = dealii::Utilities::MPI::this_mpi_process(triangulation.get_communicator());
    n_ranks = dealii::Utilities::MPI::n_mpi_processes(triangulation.get_communicator());
    particles.signals.particle_lost.connect([this](const auto &, const auto &) { ++lost; });
  }

  template <int dim>
  dealii::types::particle_index
  ParticleSet<dim>::new_particle_id()
  {
    return (next_id++) * n_ranks + rank;
  }

  template <int dim>
  void
  ParticleSet<dim>::generate(
    const std::function<unsigned int(const dealii::Point<dim> &)> &material_at,
    const Initializer                                             &initial_history)
  {
    const unsigned int  n  = prm.particles_per_cell;
    const auto          n1 = static_cast<unsigned int>(std::round(std::pow(n, 1. / dim)));
    std::vector<double> properties(property_layout.n_properties(), 0.);

    for (const auto &cell : tria.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      // A generator per cell, seeded by the cell's rank-independent id.
      std::mt19937_64 random(std::hash<std::string>()(cell->id().to_string()) ^
                             (0x9e3779b97f4a7c15ull * (prm.seed + 1)));
      std::uniform_real_distribution<double> uniform(0., 1.);
      const double                           volume = cell->measure();

      for (unsigned int k = 0; k < n; ++k)
      {
        dealii::Point<dim> reference;
        if (prm.layout == InitialLayout::regular)
        {
          unsigned int index = k;
          for (unsigned int d = 0; d < dim; ++d)
          {
            reference[d] = (index % n1 + 0.5) / n1;
            index /= n1;
          }
        }
        else
          for (unsigned int d = 0; d < dim; ++d)
            reference[d] = uniform(random);
        const dealii::Point<dim> x = geometry.transform_unit_to_real_cell(cell, reference);
        properties[property_layout.material.first]         = material_at(x);
        properties[property_layout.reference_weight.first] = volume / n;
        if (property_layout.deformation.present())
          for (unsigned int d = 0; d < dim; ++d)
            properties[property_layout.deformation.first + d * dim + d] = 1.;
        if (initial_history)
          initial_history(x, dealii::ArrayView<double>(properties));
        particles.insert_particle(x, reference, new_particle_id(), cell, properties);
      }
    }
    particles.update_cached_numbers();
  }

  template <int dim>
  void
  ParticleSet<dim>::sort()
  {
    dealii::Timer timer;
    particles.sort_particles_into_subdomains_and_cells();
    sort_seconds += timer.wall_time();
  }

  template <int dim>
  double
  ParticleSet<dim>::take_sort_seconds()
  {
    const double s = sort_seconds;
    sort_seconds   = 0;
    return s;
  }

  template <int dim>
  unsigned long
  ParticleSet<dim>::take_lost()
  {
    const unsigned long n = lost;
    lost                  = 0;
    return n;
  }

  template <int dim>
  bool
  ParticleSet<dim>::mixed_materials(
    const typename dealii::Triangulation<dim>::active_cell_iterator &cell) const
  {
    const unsigned int slot     = property_layout.material.first;
    bool               first    = true;
    double             material = 0;
    for (const auto &particle : particles.particles_in_cell(cell))
    {
      const double m = particle.get_properties()[slot];
      if (!first && m != material)
        return true;
      material = m;
      first    = false;
    }
    return false;
  }

  template <int dim>
  unsigned int
  ParticleSet<dim>::max_particles(
    const typename dealii::Triangulation<dim>::active_cell_iterator &cell) const
  {
    return prm.mixed_weights != prm.weights && mixed_materials(cell) ? prm.max_per_mixed_cell :
                                                                       prm.max_per_cell;
  }

  template class ParticleSet<2>;
  template class ParticleSet<3>;
} // namespace strata::Swarm

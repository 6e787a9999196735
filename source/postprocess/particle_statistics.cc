#include <deal.II/base/mpi.h>
#include <strata/postprocess/particle_statistics.h>

namespace strata::Postprocess
{
  template <int dim>
  ParticleHistoryStatistics<dim>
  particle_history_statistics(const Swarm::ParticleSet<dim> &swarm)
  {
    const auto            &layout   = swarm.layout();
    const auto             stress   = layout.find("stress");
    const auto             plastic  = layout.find("plastic_strain");
    const auto             yielding = layout.find("yielding");
    constexpr unsigned int n        = dealii::SymmetricTensor<2, dim>::n_independent_components;

    std::vector<double> sums(n + 2, 0.); // weighted stress, weight, yielded weight
    double              max_II = 0, max_plastic = 0;
    for (const auto &p : swarm.handler())
    {
      const auto   props = p.get_properties();
      const double w     = props[layout.weight.first];
      sums[n] += w;
      if (stress.present())
      {
        dealii::SymmetricTensor<2, dim> tau;
        for (unsigned int k = 0; k < n; ++k)
        {
          tau[tau.unrolled_to_component_indices(k)] = props[stress.first + k];
          sums[k] += w * props[stress.first + k];
        }
        max_II = std::max(max_II, std::sqrt(0.5 * (tau * tau)));
      }
      if (yielding.present())
        sums[n + 1] += w * props[yielding.first];
      if (plastic.present())
        max_plastic = std::max(max_plastic, props[plastic.first]);
    }
    const MPI_Comm comm = swarm.triangulation().get_communicator();
    dealii::Utilities::MPI::sum(sums, comm, sums);
    ParticleHistoryStatistics<dim> s;
    if (sums[n] > 0)
      for (unsigned int k = 0; k < n; ++k)
        s.mean_stress[s.mean_stress.unrolled_to_component_indices(k)] = sums[k] / sums[n];
    s.max_stress_II      = dealii::Utilities::MPI::max(max_II, comm);
    s.yielding_fraction  = sums[n] > 0 ? sums[n + 1] / sums[n] : 0.;
    s.max_plastic_strain = dealii::Utilities::MPI::max(max_plastic, comm);
    return s;
  }

  template <int dim>
  std::vector<std::pair<double, dealii::Point<dim>>>
  material_centroids(const Swarm::ParticleSet<dim> &swarm, const unsigned int n_materials)
  {
    const auto         &layout = swarm.layout();
    std::vector<double> sums(n_materials * (dim + 1), 0.);
    for (const auto &p : swarm.handler())
    {
      const auto         props = p.get_properties();
      const unsigned int m     = static_cast<unsigned int>(props[layout.material.first]);
      const double       w     = props[layout.weight.first];
      if (m >= n_materials)
        continue;
      sums[m * (dim + 1)] += w;
      for (unsigned int d = 0; d < dim; ++d)
        sums[m * (dim + 1) + 1 + d] += w * p.get_location()[d];
    }
    dealii::Utilities::MPI::sum(sums, swarm.triangulation().get_communicator(), sums);
    std::vector<std::pair<double, dealii::Point<dim>>> result(n_materials);
    for (unsigned int m = 0; m < n_materials; ++m)
    {
      const double v  = sums[m * (dim + 1)];
      result[m].first = v;
      for (unsigned int d = 0; d < dim; ++d)
        result[m].second[d] = v > 0 ? sums[m * (dim + 1) + 1 + d] / v : 0.;
    }
    return result;
  }

  template std::vector<std::pair<double, dealii::Point<2>>>
  material_centroids<2>(const Swarm::ParticleSet<2> &, unsigned int);
  template std::vector<std::pair<double, dealii::Point<3>>>
  material_centroids<3>(const Swarm::ParticleSet<3> &, unsigned int);

  template ParticleHistoryStatistics<2>
  particle_history_statistics<2>(const Swarm::ParticleSet<2> &);
  template ParticleHistoryStatistics<3>
  particle_history_statistics<3>(const Swarm::ParticleSet<3> &);
} // namespace strata::Postprocess

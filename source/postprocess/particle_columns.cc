// Postprocessor: the particle census, the cost of the particles and of
// their weights (statistics.csv).

#include <deal.II/base/mpi.h>
#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class ParticleColumns : public Postprocessor<dim>
    {
    public:
      ParticleColumns(Swarm::LagrangianPoints<dim> &lagrangian, MPI_Comm comm)
          : lagrangian(lagrangian)
          , comm(comm)
      {
      }

      void
      execute(const StepState<dim> &state, Output::StatisticsTable &s) override
      {
        const auto &census = *state.census;
        s.set("particles", static_cast<double>(census.n_particles));
        s.set("particles_min_per_cell", census.min_per_cell);
        s.set("particles_mean_per_cell", census.mean_per_cell);
        s.set("particles_max_per_cell", census.max_per_cell);
        s.set("cells_mixed_materials", static_cast<double>(census.mixed_cells));
        s.set("particles_in_mixed_cells", static_cast<double>(census.particles_in_mixed_cells));
        s.set("particles_added", static_cast<double>(census.added));
        s.set("particles_split", static_cast<double>(census.split));
        s.set("particles_removed", static_cast<double>(census.removed));
        s.set("particles_lost", static_cast<double>(census.lost));
        s.set("particles_from_layout", static_cast<double>(census.from_layout));
        s.set("particle_properties", lagrangian.swarm().layout().n_properties());
        s.set("particle_advect_seconds", census.advect_seconds);
        s.set("particle_sort_seconds", census.sort_seconds);
        s.set("particle_control_seconds", census.control_seconds);
        if (census.floor_measured)
        {
          s.set("particle_floor_euler_seconds", census.floor_euler_seconds);
          s.set("particle_floor_sort_seconds", census.floor_sort_seconds);
        }
        s.set("particle_weights_seconds",
              dealii::Utilities::MPI::max(lagrangian.points().fit_seconds(), comm));
        s.set("cells_inexact_weights",
              static_cast<double>(
                dealii::Utilities::MPI::sum(lagrangian.points().n_inexact_cells(), comm)));
      }

    private:
      Swarm::LagrangianPoints<dim> &lagrangian;
      const MPI_Comm                comm;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_particle_columns(const Sources<dim> &sources)
  {
    return std::make_unique<ParticleColumns<dim>>(*sources.lagrangian, sources.comm);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_particle_columns<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_particle_columns<3>(const Sources<3> &);
} // namespace strata::Postprocess

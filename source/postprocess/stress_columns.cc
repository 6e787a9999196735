// Postprocessor: the stress history the particles carry: mean stress, the
// largest invariant, the yielding fraction and the largest plastic strain
// (statistics.csv).

#include <strata/core/component_names.h>
#include <strata/postprocess/particle_statistics.h>
#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class StressColumns : public Postprocessor<dim>
    {
    public:
      StressColumns(Swarm::LagrangianPoints<dim> &lagrangian, const Scenes::Scene<dim> &scene)
          : lagrangian(lagrangian)
          , scene(scene)
      {
      }

      void
      execute(const StepState<dim> &, Output::StatisticsTable &s) override
      {
        // A timed change may replace the law (not the particles' layout).
        if (!scene.material_model->has_history())
          return;
        const auto             h = particle_history_statistics(lagrangian.swarm());
        constexpr unsigned int n = dealii::SymmetricTensor<2, dim>::n_independent_components;
        const auto             components = Core::symmetric_tensor_components(dim);
        for (unsigned int k = 0; k < n; ++k)
          s.set("stress_" + components[k] + "_mean",
                h.mean_stress[h.mean_stress.unrolled_to_component_indices(k)]);
        s.set("stress_II_max", h.max_stress_II);
        s.set("yielding_fraction", h.yielding_fraction);
        s.set("plastic_strain_max", h.max_plastic_strain);
      }

    private:
      Swarm::LagrangianPoints<dim> &lagrangian;
      const Scenes::Scene<dim>     &scene;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_stress_columns(const Sources<dim> &sources)
  {
    return std::make_unique<StressColumns<dim>>(*sources.lagrangian, *sources.scene);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_stress_columns<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_stress_columns<3>(const Sources<3> &);
} // namespace strata::Postprocess

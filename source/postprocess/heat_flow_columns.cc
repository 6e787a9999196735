// Postprocessor: temperature range, heat flux through the fixed-temperature
// faces, Nusselt number and Blankenbach's corner gradients (statistics.csv).

#include <strata/mesh/box.h>
#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class HeatFlowColumns : public Postprocessor<dim>
    {
    public:
      HeatFlowColumns(const bool entropy_viscosity, const bool coupled)
          : entropy_viscosity(entropy_viscosity)
          , coupled(coupled)
      {
      }

      void
      execute(const StepState<dim> &state, Output::StatisticsTable &s) override
      {
        const auto &h = *state.heat_flow;
        s.set("temperature_mean", h.mean_temperature);
        s.set("temperature_min", h.min_temperature);
        s.set("temperature_max", h.max_temperature);
        for (const auto &[id, flux] : h.face_flux)
          s.set("heat_flux_" + Mesh::face_name(id, dim), flux);
        const unsigned int top = 2 * dim - 1, bottom = 2 * dim - 2;
        if (h.face_flux.count(top) && h.face_flux.count(bottom))
          s.set("nusselt", h.nusselt);
        for (unsigned int c = 0; c < h.corner_gradients.size(); ++c)
          s.set("q" + std::to_string(c + 1), h.corner_gradients[c]);
        s.set("temperature_iterations", state.temperature->iterations);
        s.set("temperature_seconds", state.temperature->seconds);
        if (entropy_viscosity)
          s.set("entropy_viscosity_max", state.temperature->max_artificial_viscosity);
        if (coupled)
        {
          // Of the step that led here (1 and 0 at the first solve).
          s.set("coupling_iterations", state.temperature->coupling_iterations);
          s.set("coupling_change", state.temperature->coupling_change);
        }
      }

    private:
      const bool entropy_viscosity, coupled;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_heat_flow_columns(const bool entropy_viscosity, const bool coupled)
  {
    return std::make_unique<HeatFlowColumns<dim>>(entropy_viscosity, coupled);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_heat_flow_columns<2>(bool, bool);
  template std::unique_ptr<Postprocessor<3>>
  make_heat_flow_columns<3>(bool, bool);
} // namespace strata::Postprocess

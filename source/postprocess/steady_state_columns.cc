// Postprocessor: the relative rate of change of vrms (and of the Nusselt
// number) that the steady-state test reads (statistics.csv).

#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class SteadyStateColumns : public Postprocessor<dim>
    {
    public:
      explicit SteadyStateColumns(Core::SteadyState &steady)
          : steady(steady)
      {
      }

      void
      execute(const StepState<dim> &state, Output::StatisticsTable &s) override
      {
        const double nusselt = state.heat_flow ? state.heat_flow->nusselt : 0.;
        const double rate =
          steady.observe(state.step, state.time, state.dt, state.velocity->vrms, nusselt);
        if (steady.enabled() && state.step > 0 && state.dt > 0)
          s.set("rate_of_change", rate);
      }

    private:
      Core::SteadyState &steady;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_steady_state_columns(const Sources<dim> &sources)
  {
    return std::make_unique<SteadyStateColumns<dim>>(*sources.steady_state);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_steady_state_columns<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_steady_state_columns<3>(const Sources<3> &);
} // namespace strata::Postprocess

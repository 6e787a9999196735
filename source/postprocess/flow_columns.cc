// Postprocessor: the rms and largest velocity (statistics.csv).

#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class FlowColumns : public Postprocessor<dim>
    {
    public:
      void
      execute(const StepState<dim> &state, Output::StatisticsTable &s) override
      {
        s.set("vrms", state.velocity->vrms);
        s.set("max_velocity", state.velocity->max_speed);
      }
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_flow_columns()
  {
    return std::make_unique<FlowColumns<dim>>();
  }

  template std::unique_ptr<Postprocessor<2>>
  make_flow_columns<2>();
  template std::unique_ptr<Postprocessor<3>>
  make_flow_columns<3>();
} // namespace strata::Postprocess

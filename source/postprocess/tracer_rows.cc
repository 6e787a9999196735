// Postprocessor: a row of tracers.csv per step.

#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class TracerRows : public Postprocessor<dim>
    {
    public:
      TracerRows(Tracers<dim>                 &tracers,
                 Swarm::LagrangianPoints<dim> *lagrangian,
                 FE::FieldAt<dim>              temperature)
          : tracers(tracers)
          , lagrangian(lagrangian)
          , temperature(std::move(temperature))
      {
      }

      void
      execute(const StepState<dim> &state, Output::StatisticsTable &) override
      {
        tracers.write(state.step,
                      state.time,
                      state.dofs->dof_handler(),
                      *state.mapping,
                      *state.solution,
                      lagrangian ? &lagrangian->swarm() : nullptr,
                      temperature);
      }

    private:
      Tracers<dim>                 &tracers;
      Swarm::LagrangianPoints<dim> *lagrangian;
      const FE::FieldAt<dim>        temperature;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_tracer_rows(const Sources<dim> &sources)
  {
    return std::make_unique<TracerRows<dim>>(*sources.tracers,
                                             sources.lagrangian,
                                             sources.temperature_at);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_tracer_rows<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_tracer_rows<3>(const Sources<3> &);
} // namespace strata::Postprocess

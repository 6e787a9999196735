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
      TracerRows(Tracers<dim> &tracers, Swarm::LagrangianPoints<dim> *lagrangian)
          : tracers(tracers)
          , lagrangian(lagrangian)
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
                      lagrangian ? &lagrangian->swarm() : nullptr);
      }

    private:
      Tracers<dim>                 &tracers;
      Swarm::LagrangianPoints<dim> *lagrangian;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_tracer_rows(const Sources<dim> &sources)
  {
    return std::make_unique<TracerRows<dim>>(*sources.tracers, sources.lagrangian);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_tracer_rows<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_tracer_rows<3>(const Sources<3> &);
} // namespace strata::Postprocess

// Postprocessor: the mesh's cells and what the adaptation at the start of
// the step did (statistics.csv; runs that adapt only).

#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class AdaptivityColumns : public Postprocessor<dim>
    {
    public:
      AdaptivityColumns(const Mesh::AdaptationReport &report, const double &seconds)
          : report(report)
          , seconds(seconds)
      {
      }

      void
      execute(const StepState<dim> &state, Output::StatisticsTable &s) override
      {
        s.set("cells",
              static_cast<double>(
                state.dofs->dof_handler().get_triangulation().n_global_active_cells()));
        s.set("cells_refined", static_cast<double>(report.refined));
        s.set("cells_coarsened", static_cast<double>(report.coarsened));
        s.set("adapt_seconds", seconds);
      }

    private:
      const Mesh::AdaptationReport &report;
      const double                 &seconds;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_adaptivity_columns(const Sources<dim> &sources)
  {
    return std::make_unique<AdaptivityColumns<dim>>(*sources.adaptation, *sources.adapt_seconds);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_adaptivity_columns<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_adaptivity_columns<3>(const Sources<3> &);
} // namespace strata::Postprocess

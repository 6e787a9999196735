// Postprocessor: the L1 and L2 errors of velocity and pressure against the
// analytic solution of a benchmark (statistics.csv), and the errors of the
// analytic solution's own interpolant and projection in the same space.

#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class BenchmarkErrors : public Postprocessor<dim>
    {
    public:
      explicit BenchmarkErrors(const dealii::Function<dim> &exact)
          : exact(exact)
      {
      }

      void
      execute(const StepState<dim> &state, Output::StatisticsTable &s) override
      {
        const auto e = error_norms(*state.dofs, *state.mapping, *state.solution, exact);
        s.set("u_L1", e.u_L1);
        s.set("u_L2", e.u_L2);
        s.set("p_L1", e.p_L1);
        s.set("p_L2", e.p_L2);
        // The same norms for the exact solution's interpolant (velocity)
        // and cellwise L2 projection (pressure): computed from the formula,
        // not from the solve, the independent scale of the FE errors.
        const auto best = approximation_errors(*state.dofs, *state.mapping, exact);
        s.set("u_L2_interpolant", best.u_L2);
        s.set("p_L2_projection", best.p_L2);
      }

    private:
      const dealii::Function<dim> &exact;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_benchmark_errors(const Sources<dim> &sources)
  {
    return std::make_unique<BenchmarkErrors<dim>>(*sources.scene->exact_solution);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_benchmark_errors<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_benchmark_errors<3>(const Sources<3> &);
} // namespace strata::Postprocess

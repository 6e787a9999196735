// Postprocessor: the step, its time and the solvers' work (statistics.csv).

#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class SolverColumns : public Postprocessor<dim>
    {
    public:
      SolverColumns(const Scenes::Scene<dim> &scene, const Core::TimeStepper &time_stepper)
          : scene(scene)
          , time_stepper(time_stepper)
      {
      }

      void
      execute(const StepState<dim> &state, Output::StatisticsTable &s) override
      {
        const auto &report = *state.report;
        s.set("step", state.step);
        s.set("time", state.time);
        s.set("dt", state.dt);
        s.set("dofs", static_cast<double>(state.dofs->dof_handler().n_dofs()));
        s.set("outer_iterations", report.outer_total);
        s.set("inner_iterations", report.inner_total);
        // Solves of the step whose V-cycles did not converge and CG took over.
        s.set("cg_fallbacks", report.cg_fallbacks);
        s.set("residual", report.linear.relative_residual);
        s.set("converged", report.converged() ? 1. : 0.);
        if (scene.material_model->is_nonlinear())
        {
          s.set("nonlinear_iterations", report.nonlinear_iterations);
          // Of those, the solves with Newton's matrix, and the halvings of
          // Newton steps in the line search.
          s.set("newton_iterations", report.newton_iterations);
          s.set("line_search_steps", report.line_search_steps);
          s.set("nonlinear_change", report.nonlinear_change);
          // |R(u)| / |R(u_0)| at the step's solution, and per iterate.
          s.set("nonlinear_residual", report.nonlinear_residual);
          s.set("nonlinear_history", report.nonlinear_history);
          s.set("nonlinear_change_history", report.nonlinear_change_history);
          // Which test ended the iterations: residual, velocity change, or
          // none (not converged).
          s.set("nonlinear_criterion",
                report.nonlinear_criterion.empty() ? std::string("none") :
                                                     report.nonlinear_criterion);
        }
        s.set("capped_time_steps", time_stepper.n_capped_steps());
        if (time_stepper.coupling_iterated())
          s.set("coupling_retries", time_stepper.n_coupling_retries());
      }

    private:
      const Scenes::Scene<dim> &scene;
      const Core::TimeStepper  &time_stepper;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_solver_columns(const Sources<dim> &sources)
  {
    return std::make_unique<SolverColumns<dim>>(*sources.scene, *sources.time_stepper);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_solver_columns<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_solver_columns<3>(const Sources<3> &);
} // namespace strata::Postprocess

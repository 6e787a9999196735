#pragma once

#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <functional>
#include <ostream>
#include <strata/fe/stokes_dofs.h>
#include <strata/stokes/nonlinear_parameters.h>
#include <strata/stokes/stokes_assembler.h>
#include <strata/stokes/stokes_solver.h>
#include <strata/stokes/stokes_system.h>
#include <string>

namespace strata::Stokes
{
  /** What the Stokes solve of one step did, nonlinear iterations included. */
  struct NonlinearReport
  {
    /** The linear solve of the last iteration. */
    SolveReport  linear;
    unsigned int outer_total = 0;
    unsigned int inner_total = 0;
    /** Linear solves whose V-cycle iterations gave way to CG inner solves
     * (SolveReport::cg_fallback). */
    unsigned int cg_fallbacks = 0;
    /** Linear solves of the nonlinear iterations. */
    unsigned int nonlinear_iterations = 1;
    /** Of those, the solves with Newton's matrix. */
    unsigned int newton_iterations = 0;
    /** Halvings of Newton steps in the line search. */
    unsigned int line_search_steps = 0;
    /** |u_k - u_{k-1}| / |u_k| of the last iteration. */
    double nonlinear_change = 0;
    /** |R(u_k)| / |R(u_0)| of the solution of the step: the residual of the
     * Stokes system assembled at the solution itself, relative to the one at
     * the initial guess (StokesSolver::residual_norm). */
    double nonlinear_residual = 0;
    /** |R(u_0)|, the residual at the initial guess (scaled system). */
    double initial_nonlinear_residual = 0;
    /** The relative residuals |R(u_k)| / |R(u_0)|, k = 0, 1, ...,
     * ';'-separated. */
    std::string nonlinear_history;
    /** The velocity changes of the iterations, ';'-separated. */
    std::string nonlinear_change_history;
    /** Which test ended the iterations: "residual", "velocity change", or
     * empty (not converged, or a linear law). */
    std::string nonlinear_criterion;
    bool        nonlinear_converged = true;
    double      assembly_seconds    = 0;

    /** Whether the linear and the nonlinear iterations converged. */
    bool
    converged() const
    {
      return linear.converged && nonlinear_converged;
    }
  };

  /**
   * The Stokes solve of one step: assemble at the integration points, solve,
   * and for a law that depends on the solution repeat (Picard iterations on
   * the effective viscosity, or Newton's with a backtracking line search on
   * the residual and Eisenstat-Walker forcing, doc/method.md section 9) until the nonlinear
   * residual has fallen by 'Residual tolerance' or the relative change of
   * the velocity is below 'Tolerance', or the iterations run out. Every
   * iterate's residual is measured at its own assembly, the solution's too:
   * a converged step ends with an assembly at its solution (so that the
   * viscosities of the output belong to it), without a further solve. A NaN
   * or Inf in a solution stops the run (Core::RunError, on every rank).
   */
  template <int dim>
  class NonlinearSolver
  {
  public:
    NonlinearSolver(const NonlinearParameters &parameters,
                    const FE::StokesDofs<dim> &dofs,
                    StokesAssembler<dim>      &assembler,
                    const StokesSolver<dim>   &solver,
                    StokesSystem<dim>         &system);

    /**
     * Solve at the state of @p inputs (whose current_solution is
     * @p ghosted_solution) for step @p step at @p time. @p solution (owned)
     * is the initial guess on entry; both vectors hold the result on exit.
     * @p before_assembly is called before every assembly (e.g. to reset the
     * counters of the integration points), @p after_assembly after it.
     */
    NonlinearReport
    solve(const AssemblyInputs<dim>                  &inputs,
          bool                                        nonlinear,
          bool                                        pressure_null_space,
          unsigned int                                step,
          double                                      time,
          dealii::TrilinosWrappers::MPI::BlockVector &solution,
          dealii::TrilinosWrappers::MPI::BlockVector &ghosted_solution,
          CellMaterialFields                         *fields,
          const std::function<void()>                &before_assembly = {},
          const std::function<void()>                &after_assembly  = {}) const;

    /** A check called before every iteration on every rank, that may throw
     * to abandon the step (StokesSolver::set_interruption_check). */
    void
    set_interruption_check(std::function<void()> check)
    {
      interruption_check = std::move(check);
    }

  private:
    std::function<void()>      interruption_check;
    const NonlinearParameters &parameters;
    const FE::StokesDofs<dim> &dofs;
    StokesAssembler<dim>      &assembler;
    const StokesSolver<dim>   &solver;
    StokesSystem<dim>         &system;
  };

  /**
   * The forcing term of a Newton solve (Eisenstat and Walker 1996, choice
   * 2): the linear residual may stop at this fraction of the nonlinear
   * residual it starts from. @p residual and @p previous_residual are the
   * relative nonlinear residuals of this iterate and the last, @p
   * previous_forcing the last forcing (0: none yet, then 0.1).
   */
  double
  newton_forcing(double residual, double previous_residual, double previous_forcing);

  /**
   * What the report of a step's solve asks for. A warning on @p out (where
   * @p print) if the solver had to remove an inconsistency of the prescribed
   * boundary velocities (a net flux through a closed box). And after a step
   * whose linear solve or nonlinear iterations did not converge: a message that says how far they
   * got, why they stopped and what to change (the advice depends on @p averaging_is_harmonic and
   * @p any_plastic), thrown as a Core::RunError where 'On nonconvergence =
   * stop' (the step's output is written by then), else a warning on @p out
   * (where @p print). Nothing for a converged step.
   */
  void
  act_on_report(const NonlinearReport     &report,
                unsigned int               step,
                double                     time,
                const SolverParameters    &solver,
                const NonlinearParameters &nonlinear,
                bool                       averaging_is_harmonic,
                bool                       any_plastic,
                std::ostream              &out,
                bool                       print);
} // namespace strata::Stokes

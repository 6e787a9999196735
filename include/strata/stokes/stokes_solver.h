#pragma once

#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <functional>
#include <strata/fe/stokes_dofs.h>
#include <strata/stokes/solver_parameters.h>
#include <strata/stokes/stokes_system.h>
#include <string>

namespace strata::Stokes
{
  /** What a Stokes solve did. */
  struct SolveReport
  {
    bool         converged        = false;
    unsigned int outer_iterations = 0;
    /** AMG V-cycles or inner CG iterations, summed over the solve. */
    unsigned int inner_iterations = 0;
    /** ||b - K x|| / ||b|| of the scaled system after the solve. */
    double relative_residual = 0;
    /** Part of the continuity right-hand side along the constant pressure
     * mode (removed; large values mean inconsistent boundary fluxes). */
    double removed_inconsistency = 0;
    /** Why a solve that did not converge stopped (empty if it did). */
    std::string stop_reason;
    /** Whether it stopped at 'Maximum iterations' while still converging
     * (so that more iterations may help). */
    bool iteration_limit = false;
    /** Whether V-cycle iterations did not converge and CG inner solves
     * took over ('Velocity block solve = V-cycle then CG'). */
    bool cg_fallback = false;
    /** Whether the AMG of the previous solve was used again (the matrix
     * had not changed). */
    bool   preconditioner_reused = false;
    double setup_seconds         = 0;
    double solve_seconds         = 0;
  };

  /**
   * Solves the assembled Stokes system with the method of the prm, returning
   * a solution with physical pressure units, constraints distributed, and
   * (without an open boundary) a pressure of zero mean.
   */
  template <int dim>
  class StokesSolver
  {
  public:
    StokesSolver(const FE::StokesDofs<dim>  &dofs,
                 const dealii::Mapping<dim> &mapping,
                 const SolverParameters     &parameters);

    /**
     * @p solution (owned, physical pressure) is the initial guess on entry.
     * Non-convergence is reported, not thrown: the caller decides. The
     * velocity block's AMG is built into @p system, or reused from there if
     * it was built for the same matrix version. With @p residual_target > 0
     * the solve may also stop once its residual |b - K x| (scaled system) is
     * at most that (a Newton step's inexact solve).
     */
    SolveReport
    solve(StokesSystem<dim>                          &system,
          bool                                        pressure_null_space,
          dealii::TrilinosWrappers::MPI::BlockVector &solution,
          double                                      residual_target = 0) const;

    /**
     * ||b - K x|| of the assembled, scaled system at @p solution (owned,
     * physical pressure; x holds pressure / s): the residual the solve
     * starts from, with the continuity right-hand side filtered as in solve()
     * and the rows of constrained DoFs left out. Assembled at the solution's
     * own state (its viscosity, its pressure in the yield stress), this is the
     * nonlinear residual of the Stokes equations at that solution.
     */
    double
    residual_norm(const StokesSystem<dim>                          &system,
                  bool                                              pressure_null_space,
                  const dealii::TrilinosWrappers::MPI::BlockVector &solution) const;

    /**
     * A check called once per outer iteration, on every rank at the same
     * iteration, that may throw to abandon the solve (a stop on signal:
     * Checkpoint::StopSignal's contract); empty: none.
     */
    void
    set_interruption_check(std::function<void()> check)
    {
      interruption_check = std::move(check);
    }

  private:
    const FE::StokesDofs<dim>  &dofs;
    const dealii::Mapping<dim> &mapping;
    const SolverParameters     &parameters;
    std::function<void()>       interruption_check;
  };
} // namespace strata::Stokes

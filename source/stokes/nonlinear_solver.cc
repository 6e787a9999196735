#include <deal.II/base/timer.h>
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/fe/solution_check.h>
#include <strata/stokes/nonlinear_solver.h>

namespace strata::Stokes
{
  template <int dim>
  NonlinearSolver<dim>::NonlinearSolver(const NonlinearParameters &parameters,
                                        const FE::StokesDofs<dim> &dofs,
                                        StokesAssembler<dim>      &assembler,
                                        const StokesSolver<dim>   &solver,
                                        StokesSystem<dim>         &system)
      : parameters(parameters)
      , dofs(dofs)
      , assembler(assembler)
      , solver(solver)
      , system(system)
  {
  }

  template <int dim>
  NonlinearReport
  NonlinearSolver<dim>::solve(const AssemblyInputs<dim>                  &in,
                              const bool                                  nonlinear,
                              const bool                                  null_space,
                              const unsigned int                          step,
                              const double                                time,
                              dealii::TrilinosWrappers::MPI::BlockVector &solution,
                              dealii::TrilinosWrappers::MPI::BlockVector &ghosted_solution,
                              CellMaterialFields                         *fields,
                              const std::function<void()>                &before_assembly,
                              const std::function<void()>                &after_assembly) const
  {
    const unsigned int max_iterations = nonlinear ? parameters.max_iterations : 1;
    NonlinearReport    report;
    bool               change_met = false;
    const auto         append     = [](std::string &history, const double value)
    {
      std::ostringstream h;
      h.precision(3);
      h << (history.empty() ? "" : ";") << value;
      history += h.str();
    };
    // Iteration k assembles at u_{k-1}, measures its residual, and solves
    // for u_k unless u_{k-1} has converged; the last pass only measures.
    for (unsigned int iteration = 1;; ++iteration)
    {
      if (iteration > 1 && interruption_check)
        interruption_check();
      dealii::Timer assembly_timer;
      if (before_assembly)
        before_assembly();
      assembler.assemble(in, system, fields);
      report.assembly_seconds += assembly_timer.wall_time();
      if (after_assembly)
        after_assembly();

      if (nonlinear)
      {
        const double residual = solver.residual_norm(system, null_space, solution);
        if (iteration == 1)
          report.initial_nonlinear_residual = residual;
        const double r0           = report.initial_nonlinear_residual;
        report.nonlinear_residual = r0 > 0 ? residual / r0 : 0.;
        append(report.nonlinear_history, report.nonlinear_residual);
        if (iteration > 1)
        {
          if (parameters.residual_tolerance > 0 &&
              report.nonlinear_residual <= parameters.residual_tolerance)
            report.nonlinear_criterion = "residual";
          else if (change_met)
            report.nonlinear_criterion = "velocity change";
          report.nonlinear_converged = !report.nonlinear_criterion.empty();
          if (report.nonlinear_converged || iteration > max_iterations)
            break;
        }
      }

      const dealii::TrilinosWrappers::MPI::Vector previous = solution.block(0);
      try
      {
        report.linear = solver.solve(system, null_space, solution);
      }
      catch (const Core::RunError &e)
      {
        throw Core::RunError("step " + std::to_string(step) + " (t = " + Core::format_number(time) +
                             "): " + e.what());
      }
      report.outer_total += report.linear.outer_iterations;
      report.inner_total += report.linear.inner_iterations;
      report.cg_fallbacks += report.linear.cg_fallback ? 1 : 0;
      ghosted_solution = solution;

      if (const auto bad = FE::find_non_finite(dofs.dof_handler(), ghosted_solution);
          bad.found || !std::isfinite(report.linear.relative_residual))
      {
        std::ostringstream message;
        message << "the Stokes solution of step " << step << " (t = " << time << ") has a "
                << "NaN or Inf value";
        if (bad.found)
          message << " in the " << (bad.component < dim ? "velocity" : "pressure")
                  << ", in the cell centred at (" << bad.location << ")";
        message << "; check the material properties (a viscosity that is not positive or "
                   "not finite there, e.g. a creep law at a strain rate near 0 without "
                   "'Materials/Maximum viscosity'), the boundary conditions and the "
                   "expressions there. The output of the previous step is kept";
        throw Core::RunError(message.str());
      }
      if (!nonlinear)
        break;

      dealii::TrilinosWrappers::MPI::Vector change = solution.block(0);
      change -= previous;
      const double norm           = solution.block(0).l2_norm();
      report.nonlinear_change     = norm > 0 ? change.l2_norm() / norm : 0.;
      report.nonlinear_iterations = iteration;
      append(report.nonlinear_change_history, report.nonlinear_change);
      change_met = parameters.tolerance > 0 && report.nonlinear_change < parameters.tolerance;
    }
    return report;
  }

  namespace
  {
    /** A ';'-separated history for a message: the first and the last four
     * values of a long one, with the count (the whole is in statistics.csv). */
    std::string
    abbreviated(const std::string &history)
    {
      const auto values = Core::split_list(history, ';');
      if (values.size() <= 10)
        return history;
      std::string out;
      for (std::size_t i = 0; i < 4; ++i)
        out += values[i] + ";";
      out += "...";
      for (std::size_t i = values.size() - 4; i < values.size(); ++i)
        out += ";" + values[i];
      return out + " (" + std::to_string(values.size()) + " values, all in statistics.csv)";
    }
  } // namespace

  void
  act_on_report(const NonlinearReport     &report,
                const unsigned int         step,
                const double               time,
                const SolverParameters    &solver,
                const NonlinearParameters &nonlinear,
                const bool                 averaging_is_harmonic,
                const bool                 any_plastic,
                std::ostream              &out,
                const bool                 print)
  {
    if (report.linear.removed_inconsistency > 1e-6 && print)
      out << "Warning: the prescribed boundary velocities have a net flux through "
             "the closed box ("
          << report.linear.removed_inconsistency
          << " of the continuity right-hand side); incompressible flow cannot satisfy "
             "them and the solver used the nearest consistent data. Open a boundary, "
             "balance the fluxes, or give a material a bulk viscosity."
          << std::endl;
    if (!report.linear.converged)
    {
      std::ostringstream message;
      message << "the Stokes solve of step " << step << " (t = " << time
              << ") did not converge: " << report.linear.outer_iterations
              << " iterations, relative residual " << report.linear.relative_residual
              << " (tolerance " << solver.tolerance << ")";
      if (!report.linear.stop_reason.empty())
        message << "; it stopped because " << report.linear.stop_reason;
      message << ". ";
      if (report.linear.iteration_limit)
        message << "Raise 'Stokes solver/Maximum iterations', ";
      else
        message << "More iterations will not help: ";
      message << "check the viscosity contrast (";
      if (!averaging_is_harmonic)
        message << "try 'Materials/Viscosity averaging = harmonic', or ";
      message << "bound it with 'Materials/Minimum viscosity' and "
                 "'Materials/Maximum viscosity'";
      if (any_plastic)
        message << "; yielding materials can weaken without bound: give "
                   "'Materials/Minimum viscosity'";
      message << "), or set 'Stokes solver/On nonconvergence = warn'";
      if (solver.stop_on_failure)
        throw Core::RunError(message.str() + ". The output of this step was written.");
      if (print)
        out << "Warning: " << message.str() << std::endl;
    }
    if (!report.nonlinear_converged)
    {
      std::ostringstream message;
      message << "the nonlinear iterations of step " << step << " (t = " << time
              << ") did not converge after " << report.nonlinear_iterations
              << " iterations: relative residual " << report.nonlinear_residual
              << " (Residual tolerance " << nonlinear.residual_tolerance << "; history "
              << abbreviated(report.nonlinear_history) << "), velocity change "
              << report.nonlinear_change << " (Tolerance " << nonlinear.tolerance << "; history "
              << abbreviated(report.nonlinear_change_history)
              << "). Raise 'Nonlinear solver/Maximum iterations', shorten the time "
                 "step, or set 'Nonlinear solver/On nonconvergence = warn'";
      if (nonlinear.stop_on_failure)
        throw Core::RunError(message.str() + ". The output of this step was written.");
      if (print)
        out << "Warning: " << message.str() << std::endl;
    }
  }

  template class NonlinearSolver<2>;
  template class NonlinearSolver<3>;
} // namespace strata::Stokes

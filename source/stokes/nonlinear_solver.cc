#include <algorithm>
#include <cmath>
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

  double
  newton_forcing(const double residual,
                 const double previous_residual,
                 const double previous_forcing)
  {
    // Eisenstat and Walker (1996), choice 2 (gamma = 0.9, exponent 2); 0.1
    // for the first Newton step and at most (their safeguard against a
    // forcing that falls too fast, max(eta, gamma eta_prev^2) where that
    // exceeds 0.1, never acts below this cap).
    constexpr double gamma = 0.9, largest = 0.1;
    if (!(previous_residual > 0) || !(previous_forcing > 0))
      return largest;
    const double ratio = residual / previous_residual;
    return std::min(gamma * ratio * ratio, largest);
  }

  namespace
  {
    /** Append @p value to the ';'-separated @p history (3 digits). */
    void
    append(std::string &history, const double value)
    {
      std::ostringstream h;
      h.precision(3);
      h << (history.empty() ? "" : ";") << value;
      history += h.str();
    }

    /**
     * Record an accepted iterate in @p report: its residual @p residual
     * (the first one, before any solve, is the reference), and after
     * @p solves > 0 solves its velocity change against @p previous and which
     * test it meets. Returns whether one is met (never before a solve).
     */
    bool
    record_iterate(const NonlinearParameters                   &parameters,
                   const double                                 residual,
                   const dealii::TrilinosWrappers::MPI::Vector &velocity,
                   const dealii::TrilinosWrappers::MPI::Vector &previous,
                   const unsigned int                           solves,
                   NonlinearReport                             &report)
    {
      bool change_met = false;
      if (solves == 0)
        report.initial_nonlinear_residual = residual;
      else
      {
        dealii::TrilinosWrappers::MPI::Vector change = velocity;
        change -= previous;
        const double norm       = velocity.l2_norm();
        report.nonlinear_change = norm > 0 ? change.l2_norm() / norm : 0.;
        append(report.nonlinear_change_history, report.nonlinear_change);
        change_met = parameters.tolerance > 0 && report.nonlinear_change < parameters.tolerance;
      }
      const double r0           = report.initial_nonlinear_residual;
      report.nonlinear_residual = r0 > 0 ? residual / r0 : 0.;
      append(report.nonlinear_history, report.nonlinear_residual);
      if (solves == 0)
        return false;
      // A linear solve that had nothing to do (its start already met the
      // linear tolerance relative to the right-hand side) leaves a fixed
      // point: a step that starts converged (the residual cannot fall
      // relative to its own small start) ends there too.
      if ((parameters.residual_tolerance > 0 &&
           report.nonlinear_residual <= parameters.residual_tolerance) ||
          report.linear.outer_iterations == 0)
        report.nonlinear_criterion = "residual";
      else if (change_met)
        report.nonlinear_criterion = "velocity change";
      report.nonlinear_converged = !report.nonlinear_criterion.empty();
      return report.nonlinear_converged;
    }

    /** Stop the run, naming where, if the solution of a solve (or its
     * residual) is not finite. */
    template <int dim>
    void
    stop_if_not_finite(const dealii::DoFHandler<dim>                    &dof_handler,
                       const dealii::TrilinosWrappers::MPI::BlockVector &ghosted_solution,
                       const SolveReport                                &linear,
                       const unsigned int                                step,
                       const double                                      time)
    {
      const auto bad = FE::find_non_finite(dof_handler, ghosted_solution);
      if (!bad.found && std::isfinite(linear.relative_residual))
        return;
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
  } // namespace

  template <int dim>
  NonlinearReport
  NonlinearSolver<dim>::solve(const AssemblyInputs<dim>                  &inputs,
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
    const unsigned int  max_iterations = nonlinear ? parameters.max_iterations : 1;
    NonlinearReport     report;
    AssemblyInputs<dim> in        = inputs;
    in.newton                     = nonlinear && parameters.scheme == NonlinearScheme::newton;
    in.newton_pressure_derivative = parameters.pressure_derivative;
    const auto assemble           = [&]()
    {
      dealii::Timer assembly_timer;
      if (before_assembly)
        before_assembly();
      assembler.assemble(in, system, fields);
      report.assembly_seconds += assembly_timer.wall_time();
      if (after_assembly)
        after_assembly();
    };
    using BlockVector = dealii::TrilinosWrappers::MPI::BlockVector;
    // The iterate a solve started from and the velocity of the last
    // accepted iterate; after a Newton solve, its step (for the line search).
    BlockVector                           start, direction;
    dealii::TrilinosWrappers::MPI::Vector previous;
    bool                                  searching = false, newton_failed = false;
    double                                lambda = 1, accepted_residual = 0, forcing = 0;
    unsigned int                          halvings = 0, solves = 0;

    // Each pass assembles at the current iterate and measures its residual;
    // a Newton step whose residual did not fall enough is halved (and the
    // pass repeated); then the tests, and a solve unless they are met.
    for (;;)
    {
      if (solves > 0 && interruption_check)
        interruption_check();
      assemble();
      if (nonlinear)
      {
        const double residual = solver.residual_norm(system, null_space, solution);
        // A Newton step without sufficient decrease is halved, up to the
        // limit.
        const bool too_little = searching && residual > (1 - 1e-4 * lambda) * accepted_residual;
        if (too_little && halvings < parameters.max_line_search_steps)
        {
          lambda /= 2;
          ++halvings;
          ++report.line_search_steps;
          solution = start;
          solution.add(lambda, direction);
          ghosted_solution = solution;
          continue;
        }
        // A Newton step that the halvings could not make decrease the
        // residual: Newton does not help from here, and the rest of the
        // step is Picard's (re-assembled in its form).
        if (too_little)
        {
          newton_failed = true;
          in.newton     = false;
          assemble();
        }
        searching = false;
        const bool met =
          record_iterate(parameters, residual, solution.block(0), previous, solves, report);
        if (solves > 0 && (met || solves >= max_iterations))
          break;
        if (!in.newton && !newton_failed &&
            parameters.scheme == NonlinearScheme::picard_then_newton &&
            report.nonlinear_residual <= parameters.newton_switch_tolerance)
        {
          // The residual is the same in both forms; the matrix is not.
          in.newton = true;
          assemble();
        }
        if (const double r0 = report.initial_nonlinear_residual;
            in.newton && parameters.eisenstat_walker)
          forcing = newton_forcing(report.nonlinear_residual,
                                   accepted_residual > 0 && r0 > 0 ? accepted_residual / r0 : 0.,
                                   forcing);
        accepted_residual = residual;
      }

      if (in.newton)
        start = solution;
      previous = solution.block(0);
      try
      {
        // The forcing is relative to the nonlinear residual of the iterate,
        // the residual this solve starts from (the rows of constrained DoFs
        // aside).
        report.linear =
          solver.solve(system, null_space, solution, in.newton ? forcing * accepted_residual : 0.);
      }
      catch (const Core::RunError &e)
      {
        throw Core::RunError("step " + std::to_string(step) + " (t = " + Core::format_number(time) +
                             "): " + e.what());
      }
      ++solves;
      report.nonlinear_iterations = solves;
      report.newton_iterations += in.newton ? 1 : 0;
      report.outer_total += report.linear.outer_iterations;
      report.inner_total += report.linear.inner_iterations;
      report.cg_fallbacks += report.linear.cg_fallback ? 1 : 0;
      ghosted_solution = solution;

      stop_if_not_finite(dofs.dof_handler(), ghosted_solution, report.linear, step, time);
      if (!nonlinear)
        break;
      if (in.newton)
      {
        direction = solution;
        direction -= start;
        lambda    = 1;
        halvings  = 0;
        searching = parameters.max_line_search_steps > 0;
      }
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

#include <algorithm>
#include <cctype>
#include <cmath>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/stokes/pressure_null_space.h>
#include <strata/stokes/stokes_solver.h>
#include <strata/stokes/velocity_multigrid.h>
#include <string>
#include <vector>

namespace strata::Stokes
{
  namespace
  {
    using Vector      = dealii::TrilinosWrappers::MPI::Vector;
    using BlockVector = dealii::TrilinosWrappers::MPI::BlockVector;
    using Matrix      = dealii::TrilinosWrappers::SparseMatrix;

    /**
     * A failure inside Trilinos or ML (not a non-convergence, which is
     * reported): a RunError naming the solver's stage and what to try.
     */
    [[noreturn]] void
    throw_solver_failure(const std::string &stage, const dealii::ExceptionBase &e)
    {
      std::ostringstream info;
      e.print_info(info);
      std::string message = info.str();
      while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
        message.pop_back();
      while (!message.empty() && std::isspace(static_cast<unsigned char>(message.front())))
        message.erase(message.begin());
      throw Core::RunError("the Stokes solver failed in " + stage + " (" + message +
                           "); check the viscosity contrast and the boundary conditions, "
                           "or try 'Materials/Viscosity averaging = harmonic' or "
                           "'Materials/Minimum viscosity'");
    }

    /** One inner CG solve takes at most this many iterations. */
    constexpr unsigned int max_inner_per_solve = 5000;

    /**
     * The control of an outer Krylov solve that also stops early, as a
     * failure, when the residual stagnates (it fell by less than a factor
     * over the last `window` iterations) or when the inner iterations have
     * used up their budget; reason() says which.
     */
    class GuardedControl : public dealii::SolverControl
    {
    public:
      GuardedControl(const unsigned int           max_steps,
                     const double                 tolerance,
                     const unsigned int           window,
                     const double                 decrease,
                     const unsigned int           inner_budget,
                     const unsigned int          &inner_used,
                     const std::function<void()> &interruption_check)
          : dealii::SolverControl(max_steps, tolerance)
          , window(window)
          , decrease(decrease)
          , inner_budget(inner_budget)
          , inner_used(inner_used)
          , interruption_check(interruption_check)
      {
      }

      State
      check(const unsigned int step, const double value) override
      {
        // Called by the Krylov method at every iteration on every rank.
        if (interruption_check)
          interruption_check();
        const State state = dealii::SolverControl::check(step, value);
        if (state != iterate)
        {
          if (state == failure)
          {
            limit = std::isfinite(value);
            why   = limit ? "it reached 'Stokes solver/Maximum iterations'" :
                            "its residual is not a number";
          }
          return state;
        }
        history.push_back(value);
        if (window > 0 && history.size() > window &&
            value > (1. - decrease) * history[history.size() - 1 - window])
        {
          why = "it stagnated: the residual fell by less than " +
                std::to_string(static_cast<int>(100 * decrease + 0.5)) + "% over the last " +
                std::to_string(window) + " iterations";
          return fail();
        }
        if (inner_used > inner_budget)
        {
          why = "its inner velocity solves used " + std::to_string(inner_used) +
                " iterations, more than 'Stokes solver/Maximum inner iterations' (" +
                std::to_string(inner_budget) + ")";
          return fail();
        }
        return iterate;
      }

      const std::string &
      reason() const
      {
        return why;
      }

      /** Whether it stopped at the iteration limit (not early). */
      bool
      at_iteration_limit() const
      {
        return limit;
      }

    private:
      State
      fail()
      {
        lcheck = failure;
        return failure;
      }

      const unsigned int           window;
      const double                 decrease;
      const unsigned int           inner_budget;
      const unsigned int          &inner_used;
      const std::function<void()> &interruption_check;
      std::vector<double>          history;
      std::string                  why;
      bool                         limit = false;
    };

    /**
     * Runs one Krylov solve under @p control and records in @p report
     * whether it converged or why it stopped (stop_reason and
     * iteration_limit are those of this solve); a failure inside Trilinos
     * becomes a RunError naming @p stage.
     */
    template <typename Solve>
    void
    run_guarded(const std::string    &stage,
                const GuardedControl &control,
                SolveReport          &report,
                const Solve          &solve)
    {
      report.stop_reason.clear();
      report.iteration_limit = false;
      try
      {
        solve();
        report.converged = true;
      }
      catch (const dealii::SolverControl::NoConvergence &)
      {
        report.stop_reason     = control.reason();
        report.iteration_limit = control.at_iteration_limit();
      }
      catch (const dealii::ExceptionBase &e)
      {
        throw_solver_failure(stage, e);
      }
    }

    /** One V-cycle of the velocity block: AMG's or geometric multigrid's. */
    template <int dim>
    class VelocityCycle
    {
    public:
      VelocityCycle(const dealii::TrilinosWrappers::PreconditionAMG *amg,
                    const VelocityMultigrid<dim>                    *multigrid)
          : amg(amg)
          , multigrid(multigrid)
      {
      }

      void
      vmult(Vector &dst, const Vector &src) const
      {
        if (multigrid)
          multigrid->vmult(dst, src);
        else
          amg->vmult(dst, src);
      }

    private:
      const dealii::TrilinosWrappers::PreconditionAMG *amg;
      const VelocityMultigrid<dim>                    *multigrid;
    };

    /**
     * Applies A^{-1}: one V-cycle, or CG preconditioned by V-cycles to a
     * relative tolerance (use_cg, which may change between solves).
     */
    template <int dim>
    class VelocityInverse
    {
    public:
      VelocityInverse(const Matrix             &A,
                      const VelocityCycle<dim> &cycle,
                      const bool                use_cg,
                      const double              tolerance)
          : use_cg(use_cg)
          , A(A)
          , cycle(cycle)
          , tolerance(tolerance)
      {
      }

      void
      vmult(Vector &dst, const Vector &src) const
      {
        if (!use_cg)
        {
          cycle.vmult(dst, src);
          ++iterations;
          return;
        }
        dealii::SolverControl    control(max_inner_per_solve, tolerance * src.l2_norm());
        dealii::SolverCG<Vector> cg(control);
        dst = 0;
        try
        {
          cg.solve(A, dst, src, cycle);
        }
        catch (const dealii::SolverControl::NoConvergence &)
        {
          // Inside a flexible preconditioner an inexact solve is fine; the
          // outer iteration decides convergence.
        }
        iterations += control.last_step();
      }

      mutable unsigned int iterations = 0;
      bool                 use_cg;

    private:
      const Matrix             &A;
      const VelocityCycle<dim> &cycle;
      const double              tolerance;
    };

    /** P^{-1} for P = [A B^T; 0 -S]: z_p = -S^{-1} r_p, z_u = A^{-1}(r_u - B^T z_p). */
    template <int dim>
    class BlockTriangular
    {
    public:
      BlockTriangular(const dealii::TrilinosWrappers::BlockSparseMatrix &K,
                      const VelocityInverse<dim>                        &A_inverse,
                      const CellBlockInverse                            &S_inverse)
          : K(K)
          , A_inverse(A_inverse)
          , S_inverse(S_inverse)
      {
      }

      void
      vmult(BlockVector &dst, const BlockVector &src) const
      {
        S_inverse.vmult(dst.block(1), src.block(1));
        dst.block(1) *= -1.;
        tmp.reinit(src.block(0), true);
        K.block(0, 1).vmult(tmp, dst.block(1));
        tmp.sadd(-1., src.block(0));
        A_inverse.vmult(dst.block(0), tmp);
      }

    private:
      const dealii::TrilinosWrappers::BlockSparseMatrix &K;
      const VelocityInverse<dim>                        &A_inverse;
      const CellBlockInverse                            &S_inverse;
      mutable Vector                                     tmp;
    };

    /** S = B A^{-1} B^T applied with an inner solve. */
    template <int dim>
    class SchurComplement
    {
    public:
      SchurComplement(const dealii::TrilinosWrappers::BlockSparseMatrix &K,
                      const VelocityInverse<dim>                        &A_inverse)
          : K(K)
          , A_inverse(A_inverse)
      {
      }

      void
      vmult(Vector &dst, const Vector &src) const
      {
        u1.reinit(K.block(0, 1).locally_owned_range_indices(), src.get_mpi_communicator());
        u2.reinit(u1, true);
        K.block(0, 1).vmult(u1, src);
        A_inverse.vmult(u2, u1);
        K.block(1, 0).vmult(dst, u2);
        // S = B A^-1 B^T - K_pp (K_pp = -C in compressible cells).
        p1.reinit(dst, true);
        K.block(1, 1).vmult(p1, src);
        dst -= p1;
      }

    private:
      const dealii::TrilinosWrappers::BlockSparseMatrix &K;
      const VelocityInverse<dim>                        &A_inverse;
      mutable Vector                                     u1, u2, p1;
    };

    /** The Schur preconditioner with the constant mode filtered out. */
    template <int dim>
    class FilteredSchurPreconditioner
    {
    public:
      FilteredSchurPreconditioner(const CellBlockInverse       &S_inverse,
                                  const PressureNullSpace<dim> *null_space)
          : S_inverse(S_inverse)
          , null_space(null_space)
      {
      }

      void
      vmult(Vector &dst, const Vector &src) const
      {
        S_inverse.vmult(dst, src);
        if (null_space)
          null_space->filter(dst);
      }

    private:
      const CellBlockInverse       &S_inverse;
      const PressureNullSpace<dim> *null_space;
    };
  } // namespace

  template <int dim>
  StokesSolver<dim>::StokesSolver(const FE::StokesDofs<dim>  &dofs,
                                  const dealii::Mapping<dim> &mapping,
                                  const SolverParameters     &parameters)
      : dofs(dofs)
      , mapping(mapping)
      , parameters(parameters)
  {
  }

  template <int dim>
  SolveReport
  StokesSolver<dim>::solve(StokesSystem<dim> &system,
                           const bool         pressure_null_space,
                           BlockVector       &solution,
                           const double       residual_target) const
  {
    SolveReport    report;
    dealii::Timer  timer;
    const MPI_Comm comm = dofs.dof_handler().get_communicator();
    const double   s    = system.pressure_scaling;

    // The velocity block's V-cycle (AMG with the constant modes of each
    // component, or geometric multigrid), kept while the matrix is (an
    // assembly that found its inputs unchanged keeps the matrix:
    // StokesAssembler).
    if (system.amg_version != system.matrix_version || (!system.multigrid && !system.velocity_amg))
    {
      if (system.multigrid)
      {
        try
        {
          system.multigrid->build(system.matrix.block(0, 0), system.augmentation);
        }
        catch (const dealii::ExceptionBase &e)
        {
          throw_solver_failure("building the geometric multigrid of the velocity block", e);
        }
      }
      else
      {
        system.velocity_amg.reset();
        auto amg = std::make_unique<dealii::TrilinosWrappers::PreconditionAMG>();
        dealii::TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
        std::vector<bool>                                         velocity_mask(dim + 1, true);
        velocity_mask[dim] = false;
        dealii::DoFTools::extract_constant_modes(dofs.dof_handler(),
                                                 velocity_mask,
                                                 amg_data.constant_modes);
        amg_data.elliptic              = true;
        amg_data.higher_order_elements = dofs.fe().degree > 1;
        amg_data.smoother_sweeps       = parameters.amg_smoother_sweeps;
        amg_data.aggregation_threshold = parameters.amg_threshold;
        try
        {
          amg->initialize(system.matrix.block(0, 0), amg_data);
        }
        catch (const dealii::ExceptionBase &e)
        {
          throw_solver_failure("building the AMG preconditioner of the velocity block", e);
        }
        system.velocity_amg = std::move(amg);
      }
      system.amg_version = system.matrix_version;
    }
    else
      report.preconditioner_reused = true;
    const VelocityCycle<dim> cycle(system.velocity_amg.get(), system.multigrid.get());

    std::unique_ptr<PressureNullSpace<dim>> null_space;
    BlockVector                             rhs(system.rhs);
    if (pressure_null_space)
    {
      null_space                   = std::make_unique<PressureNullSpace<dim>>(dofs, mapping);
      report.removed_inconsistency = null_space->filter(rhs.block(1));
    }
    report.setup_seconds = timer.wall_time();
    timer.restart();

    // The scaled unknowns: pressure / s.
    BlockVector x(solution);
    x.block(1) /= s;
    const double rhs_norm = rhs.l2_norm();
    double       initial_residual;
    {
      BlockVector r(rhs);
      system.matrix.vmult(r, x);
      r.sadd(-1., rhs);
      initial_residual = r.l2_norm();
    }
    // The residual the Krylov method stops at.
    const double target = std::max(parameters.tolerance * rhs_norm, residual_target);

    if (rhs_norm == 0)
    {
      x                = 0;
      report.converged = true;
    }
    else if (parameters.method == SolverParameters::Method::fgmres)
    {
      using VelocitySolve = SolverParameters::VelocitySolve;
      VelocityInverse<dim>       A_inverse(system.matrix.block(0, 0),
                                     cycle,
                                     parameters.velocity_solve == VelocitySolve::cg,
                                     parameters.inner_tolerance);
      const BlockTriangular<dim> preconditioner(system.matrix, A_inverse, system.schur_inverse);
      // With 'V-cycle then CG', a solve of cheap V-cycle iterations that
      // stops without converging is followed by one with inner CG solves
      // from the same initial guess, with the limits counted afresh (from
      // the V-cycles' iterate instead, the sphere of contrast 1e6 needed
      // 16,594 CG steps against 11,268: doc/benchmarks/stokes-solver-3d.md).
      const bool  fallback = parameters.velocity_solve == VelocitySolve::v_cycle_then_cg;
      BlockVector start;
      if (fallback)
        start = x;
      for (unsigned int phase = 0;; ++phase)
      {
        const unsigned int max_steps =
          fallback && phase == 0 ?
            std::min(parameters.max_iterations, parameters.max_v_cycle_iterations) :
            parameters.max_iterations;
        GuardedControl control(max_steps,
                               target,
                               parameters.stagnation_window,
                               parameters.stagnation_decrease,
                               parameters.max_inner_iterations,
                               A_inverse.iterations,
                               interruption_check);
        // restart_length search directions, as many preconditioned ones.
        dealii::SolverFGMRES<BlockVector> fgmres(control,
                                                 dealii::SolverFGMRES<BlockVector>::AdditionalData(
                                                   parameters.restart_length));
        run_guarded("FGMRES",
                    control,
                    report,
                    [&] { fgmres.solve(system.matrix, x, rhs, preconditioner); });
        report.outer_iterations += control.last_step();
        report.inner_iterations += A_inverse.iterations;
        A_inverse.iterations = 0;
        if (report.converged || !fallback || phase > 0)
          break;
        A_inverse.use_cg   = true;
        report.cg_fallback = true;
        x                  = start;
      }
    }
    else
    {
      // Uzawa: S p = B A^{-1} f - g, then u = A^{-1} (f - B^T p).
      const double               inner = 1e-2 * parameters.tolerance;
      const VelocityInverse<dim> A_inverse(system.matrix.block(0, 0), cycle, true, inner);
      const SchurComplement<dim> S(system.matrix, A_inverse);
      const FilteredSchurPreconditioner<dim> preconditioner(system.schur_inverse, null_space.get());

      Vector u(rhs.block(0)), schur_rhs(rhs.block(1));
      A_inverse.vmult(u, rhs.block(0));
      system.matrix.block(1, 0).vmult(schur_rhs, u);
      schur_rhs -= rhs.block(1);
      if (null_space)
        null_space->filter(schur_rhs);

      GuardedControl           control(parameters.max_iterations,
                             parameters.tolerance * std::max(schur_rhs.l2_norm(), 1e-300),
                             parameters.stagnation_window,
                             parameters.stagnation_decrease,
                             parameters.max_inner_iterations,
                             A_inverse.iterations,
                             interruption_check);
      dealii::SolverCG<Vector> cg(control);
      run_guarded("Uzawa's CG",
                  control,
                  report,
                  [&] { cg.solve(S, x.block(1), schur_rhs, preconditioner); });
      report.outer_iterations = control.last_step();

      Vector f(rhs.block(0));
      system.matrix.block(0, 1).vmult(f, x.block(1));
      f.sadd(-1., rhs.block(0));
      A_inverse.vmult(x.block(0), f);
      report.inner_iterations = A_inverse.iterations;
    }

    // The true residual of the scaled system.
    BlockVector residual(rhs);
    system.matrix.vmult(residual, x);
    residual.sadd(-1., rhs);
    report.relative_residual = rhs_norm > 0 ? residual.l2_norm() / rhs_norm : 0.;
    if (!std::isfinite(report.relative_residual))
      report.converged = false;
    // The Krylov method tests its own estimate of the residual. At extreme
    // viscosity contrasts (1e20 on 770 DoFs, measured: estimate 1e-8, true
    // residual 2e-4) the two part in round-off: the true residual decides,
    // relative to the larger of the right-hand side and the initial
    // residual (a right-hand side of round-off size, as when every velocity
    // is prescribed, cannot be met relative to itself).
    constexpr double estimate_slack = 100;
    if (report.converged &&
        residual.l2_norm() >
          estimate_slack *
            std::max(parameters.tolerance * std::max(rhs_norm, initial_residual), residual_target))
    {
      report.converged   = false;
      report.stop_reason = "its true residual is more than " +
                           std::to_string(static_cast<int>(estimate_slack)) +
                           " times the tolerance, although the solver's estimate met it "
                           "(round-off: the viscosity contrast is too large for double "
                           "precision at this tolerance)";
    }

    x.block(1) *= s;
    dofs.constraints().distribute(x);
    if (null_space)
      null_space->normalise(x.block(1));
    solution             = x;
    report.solve_seconds = timer.wall_time();
    (void)comm;
    return report;
  }

  template <int dim>
  double
  StokesSolver<dim>::residual_norm(const StokesSystem<dim> &system,
                                   const bool               pressure_null_space,
                                   const BlockVector       &solution) const
  {
    BlockVector rhs(system.rhs);
    if (pressure_null_space)
      PressureNullSpace<dim>(dofs, mapping).filter(rhs.block(1));
    BlockVector x(solution);
    x.block(1) /= system.pressure_scaling;
    BlockVector r(rhs);
    system.matrix.vmult(r, x);
    r.sadd(-1., rhs);
    // A constrained row holds the constraint (its diagonal and value), not
    // an equation: the condensed rows of the other DoFs carry its part.
    dofs.constraints().set_zero(r);
    return r.l2_norm();
  }

  template class StokesSolver<2>;
  template class StokesSolver<3>;
} // namespace strata::Stokes

#include <strata/stokes/pressure_null_space.h>
#include <strata/stokes/stokes_solver.h>

#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>

namespace strata::Stokes
{
  namespace
  {
    using Vector      = dealii::TrilinosWrappers::MPI::Vector;
    using BlockVector = dealii::TrilinosWrappers::MPI::BlockVector;
    using Matrix      = dealii::TrilinosWrappers::SparseMatrix;

    /** Applies A^{-1}: one AMG V-cycle, or CG + AMG to a relative tolerance. */
    class VelocityInverse
    {
    public:
      VelocityInverse(const Matrix                            &A,
                      const dealii::TrilinosWrappers::PreconditionAMG &amg,
                      const bool                               use_cg,
                      const double                             tolerance)
        : A(A)
        , amg(amg)
        , use_cg(use_cg)
        , tolerance(tolerance)
      {}

      void
      vmult(Vector &dst, const Vector &src) const
      {
        if (!use_cg)
          {
            amg.vmult(dst, src);
            ++iterations;
            return;
          }
        dealii::SolverControl control(5000, tolerance * src.l2_norm());
        dealii::SolverCG<Vector> cg(control);
        dst = 0;
        try
          {
            cg.solve(A, dst, src, amg);
          }
        catch (const dealii::SolverControl::NoConvergence &)
          {
            // Inside a flexible preconditioner an inexact solve is fine; the
            // outer iteration decides convergence.
          }
        iterations += control.last_step();
      }

      mutable unsigned int iterations = 0;

    private:
      const Matrix                                    &A;
      const dealii::TrilinosWrappers::PreconditionAMG &amg;
      const bool                                       use_cg;
      const double                                     tolerance;
    };

    /** P^{-1} for P = [A B^T; 0 -S]: z_p = -S^{-1} r_p, z_u = A^{-1}(r_u - B^T z_p). */
    class BlockTriangular
    {
    public:
      BlockTriangular(const dealii::TrilinosWrappers::BlockSparseMatrix &K,
                      const VelocityInverse                            &A_inverse,
                      const CellBlockInverse                           &S_inverse)
        : K(K)
        , A_inverse(A_inverse)
        , S_inverse(S_inverse)
      {}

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
      const VelocityInverse                            &A_inverse;
      const CellBlockInverse                           &S_inverse;
      mutable Vector                                    tmp;
    };

    /** S = B A^{-1} B^T applied with an inner solve. */
    class SchurComplement
    {
    public:
      SchurComplement(const dealii::TrilinosWrappers::BlockSparseMatrix &K,
                      const VelocityInverse                            &A_inverse)
        : K(K)
        , A_inverse(A_inverse)
      {}

      void
      vmult(Vector &dst, const Vector &src) const
      {
        u1.reinit(K.block(0, 1).locally_owned_range_indices(),
                  src.get_mpi_communicator());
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
      const VelocityInverse                            &A_inverse;
      mutable Vector                                    u1, u2, p1;
    };

    /** The Schur preconditioner with the constant mode filtered out. */
    template <int dim>
    class FilteredSchurPreconditioner
    {
    public:
      FilteredSchurPreconditioner(const CellBlockInverse        &S_inverse,
                                  const PressureNullSpace<dim> *null_space)
        : S_inverse(S_inverse)
        , null_space(null_space)
      {}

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
  {}

  template <int dim>
  SolveReport
  StokesSolver<dim>::solve(const StokesSystem<dim> &system,
                           const bool               pressure_null_space,
                           BlockVector             &solution) const
  {
    SolveReport    report;
    dealii::Timer  timer;
    const MPI_Comm comm = dofs.dof_handler().get_communicator();
    const double   s    = system.pressure_scaling;

    // AMG on the velocity block, with the constant modes of each component.
    dealii::TrilinosWrappers::PreconditionAMG                 amg;
    dealii::TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
    std::vector<bool> velocity_mask(dim + 1, true);
    velocity_mask[dim] = false;
    dealii::DoFTools::extract_constant_modes(dofs.dof_handler(),
                                             velocity_mask,
                                             amg_data.constant_modes);
    amg_data.elliptic              = true;
    amg_data.higher_order_elements = dofs.fe().degree > 1;
    amg_data.smoother_sweeps       = parameters.amg_smoother_sweeps;
    amg_data.aggregation_threshold = parameters.amg_threshold;
    amg.initialize(system.matrix.block(0, 0), amg_data);

    std::unique_ptr<PressureNullSpace<dim>> null_space;
    BlockVector                             rhs(system.rhs);
    if (pressure_null_space)
      {
        null_space = std::make_unique<PressureNullSpace<dim>>(dofs, mapping);
        report.removed_inconsistency = null_space->filter(rhs.block(1));
      }
    report.setup_seconds = timer.wall_time();
    timer.restart();

    // The scaled unknowns: pressure / s.
    BlockVector x(solution);
    x.block(1) /= s;
    const double rhs_norm = rhs.l2_norm();

    if (rhs_norm == 0)
      {
        x = 0;
        report.converged = true;
      }
    else if (parameters.method == SolverParameters::Method::fgmres)
      {
        const VelocityInverse A_inverse(system.matrix.block(0, 0),
                                        amg,
                                        parameters.inner_cg,
                                        parameters.inner_tolerance);
        const BlockTriangular preconditioner(system.matrix,
                                             A_inverse,
                                             system.schur_inverse);
        dealii::SolverControl control(parameters.max_iterations,
                                      parameters.tolerance * rhs_norm);
        // 50 Krylov vectors (twice that stored by FGMRES): outer iterations
        // stay below that with inner CG solves; memory is 100 vectors.
        dealii::SolverFGMRES<BlockVector> fgmres(
          control, dealii::SolverFGMRES<BlockVector>::AdditionalData(50));
        try
          {
            fgmres.solve(system.matrix, x, rhs, preconditioner);
            report.converged = true;
          }
        catch (const dealii::SolverControl::NoConvergence &)
          {}
        report.outer_iterations = control.last_step();
        report.inner_iterations = A_inverse.iterations;
      }
    else
      {
        // Uzawa: S p = B A^{-1} f - g, then u = A^{-1} (f - B^T p).
        const double inner = 1e-2 * parameters.tolerance;
        const VelocityInverse A_inverse(system.matrix.block(0, 0), amg, true, inner);
        const SchurComplement S(system.matrix, A_inverse);
        const FilteredSchurPreconditioner<dim> preconditioner(
          system.schur_inverse, null_space.get());

        Vector u(rhs.block(0)), schur_rhs(rhs.block(1));
        A_inverse.vmult(u, rhs.block(0));
        system.matrix.block(1, 0).vmult(schur_rhs, u);
        schur_rhs -= rhs.block(1);
        if (null_space)
          null_space->filter(schur_rhs);

        dealii::SolverControl control(parameters.max_iterations,
                                      parameters.tolerance *
                                        std::max(schur_rhs.l2_norm(), 1e-300));
        dealii::SolverCG<Vector> cg(control);
        try
          {
            cg.solve(S, x.block(1), schur_rhs, preconditioner);
            report.converged = true;
          }
        catch (const dealii::SolverControl::NoConvergence &)
          {}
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
    report.relative_residual =
      rhs_norm > 0 ? residual.l2_norm() / rhs_norm : 0.;
    if (!std::isfinite(report.relative_residual))
      report.converged = false;

    x.block(1) *= s;
    dofs.constraints().distribute(x);
    if (null_space)
      null_space->normalise(x.block(1));
    solution = x;
    report.solve_seconds = timer.wall_time();
    (void)comm;
    return report;
  }

  template class StokesSolver<2>;
  template class StokesSolver<3>;
} // namespace strata::Stokes

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/core/parsed_function.h>
#include <strata/energy/cell_velocity.h>
#include <strata/energy/temperature_solver.h>
#include <strata/energy/time_weights.h>
#include <strata/fe/nodal_csv.h>
#include <strata/fe/node_key.h>
#include <strata/fe/solution_check.h>

namespace strata::Energy
{
  using internal::cell_supg_tau;
  using internal::CellVelocity;
  using internal::residual_values;

  namespace
  {
    using Vector = dealii::TrilinosWrappers::MPI::Vector;

    /** The temperatures T^{n+1}, T^n, T^{n-1} a solution transfer carries
     * (the order of prepare_for_repartition and prepare_for_serialization). */
    std::vector<const Vector *>
    levels(const Vector &now, const Vector &before, const Vector &earlier)
    {
      return {&now, &before, &earlier};
    }

    /** Read the three temperatures back with @p read (interpolate or
     * deserialize) into @p now, @p before, @p earlier and @p current. */
    template <typename Read>
    void
    read_levels(const dealii::IndexSet &owned,
                const MPI_Comm          comm,
                const Read             &read,
                Vector                 &now,
                Vector                 &before,
                Vector                 &earlier,
                Vector                 &current)
    {
      Vector a(owned, comm), b(owned, comm), c(owned, comm);
      read(std::vector<Vector *>{&a, &b, &c});
      now     = a;
      before  = b;
      earlier = c;
      current = a;
    }
  } // namespace


  template <int dim>
  TemperatureSolver<dim>::TemperatureSolver(
    const TemperatureParameters                             &parameters,
    const dealii::parallel::distributed::Triangulation<dim> &triangulation,
    const dealii::Mapping<dim>                              &mapping,
    const unsigned int                                       velocity_degree,
    const Core::PrmReader                                   &reader)
      : parameters(parameters)
      , triangulation(triangulation)
      , mapping(mapping)
      , comm(triangulation.get_communicator())
      , fe(parameters.degree > 0 ? parameters.degree : velocity_degree)
      , dofs(triangulation)
      , cell_dofs(triangulation)
      , reader(reader)
  {
    const dealii::Point<dim> probe;
    initial = Core::make_parsed_function<dim>(parameters.initial_temperature,
                                              1,
                                              parameters.constants,
                                              reader,
                                              "Temperature/Initial temperature",
                                              probe);
    for (const auto &[id, expression] : parameters.fixed)
      fixed[id] = Core::make_parsed_function<dim>(expression,
                                                  1,
                                                  parameters.constants,
                                                  reader,
                                                  "Temperature/Fixed temperature",
                                                  probe);
  }

  template <int dim>
  void
  TemperatureSolver<dim>::make_constraints(const double time)
  {
    constraints.clear();
    constraints.reinit(relevant);
    dealii::DoFTools::make_hanging_node_constraints(dofs, constraints);
    for (auto &[id, f] : fixed)
    {
      f->set_time(time);
      dealii::VectorTools::interpolate_boundary_values(mapping, dofs, id, *f, constraints);
    }
    constraints.close();
  }

  template <int dim>
  void
  TemperatureSolver<dim>::setup()
  {
    dofs.distribute_dofs(fe);
    owned    = dofs.locally_owned_dofs();
    relevant = dealii::DoFTools::extract_locally_relevant_dofs(dofs);
    make_constraints(0);
    dealii::TrilinosWrappers::SparsityPattern pattern(owned, owned, relevant, comm);
    dealii::DoFTools::make_sparsity_pattern(dofs,
                                            pattern,
                                            constraints,
                                            false,
                                            dealii::Utilities::MPI::this_mpi_process(comm));
    pattern.compress();
    matrix.reinit(pattern);
    rhs.reinit(owned, comm);
    current.reinit(owned, comm);
    ghosted.reinit(owned, relevant, comm);
    old_ghosted.reinit(owned, relevant, comm);
    older_ghosted.reinit(owned, relevant, comm);
    cell_dofs.distribute_dofs(cell_fe);
    artificial_viscosity.reinit(cell_dofs.locally_owned_dofs(), comm);
    artificial_viscosity_ghosted.reinit(cell_dofs.locally_owned_dofs(),
                                        dealii::DoFTools::extract_locally_relevant_dofs(cell_dofs),
                                        comm);
  }

  template <int dim>
  void
  TemperatureSolver<dim>::initialize()
  {
    initial->set_time(0);
    if (parameters.initial_file.empty())
      dealii::VectorTools::interpolate(mapping, dofs, *initial, current);
    else
    {
      const std::string  path = "Temperature/Initial temperature file";
      const std::string &file = parameters.initial_file;
      const auto nodes        = FE::read_nodal_csv<dim>(file, 1, "a temperature.csv", reader, path);
      std::map<dealii::types::global_dof_index, dealii::Point<dim>> support;
      dealii::DoFTools::map_dofs_to_support_points(mapping, dofs, support);
      unsigned int missing = 0;
      for (const auto &[i, x] : support)
        if (owned.is_element(i))
        {
          const auto it = nodes.find(FE::node_key(x));
          if (it == nodes.end())
            ++missing;
          else
            current(i) = it->second[0];
        }
      current.compress(dealii::VectorOperation::insert);
      missing = dealii::Utilities::MPI::sum(missing, comm);
      if (missing > 0)
        Core::throw_input_error(reader,
                                path,
                                "'" + file + "' lacks " + std::to_string(missing) +
                                  " of the temperature nodes of this mesh; it must come "
                                  "from a run on the same mesh or a finer one, with the "
                                  "same box and temperature degree");
    }
    make_constraints(0);
    constraints.distribute(current);
    ghosted       = current;
    old_ghosted   = current;
    older_ghosted = current;
    last_dt       = 0;
    previous_dt   = 0;
    check_finite("the initial temperature",
                 "check 'Temperature/Initial temperature' and 'Temperature/Fixed temperature' "
                 "(a division by zero, or the root or logarithm of a negative number?)");
  }

  template <int dim>
  void
  TemperatureSolver<dim>::write_nodal(const std::string &filename) const
  {
    std::map<dealii::types::global_dof_index, dealii::Point<dim>> support;
    dealii::DoFTools::map_dofs_to_support_points(mapping, dofs, support);
    std::vector<std::pair<dealii::Point<dim>, std::vector<double>>> rows;
    for (const auto &[i, x] : support)
      if (owned.is_element(i))
        rows.emplace_back(x, std::vector<double>{ghosted(i)});
    FE::write_nodal_csv<dim>(filename, {"T"}, rows, comm);
  }

  template <int dim>
  void
  TemperatureSolver<dim>::assemble(
    const dealii::DoFHandler<dim>                    &stokes_dofs,
    const dealii::TrilinosWrappers::MPI::BlockVector &stokes_solution,
    const double                                      dt,
    const TimeWeights                                &weights)
  {
    const unsigned int k       = fe.degree;
    const bool         supg    = parameters.stabilization == Stabilization::supg;
    const bool         entropy = parameters.stabilization == Stabilization::entropy_viscosity;
    const dealii::QGauss<dim>  quadrature(k + 1);
    dealii::FEValues<dim>      values = residual_values(mapping, fe, quadrature, supg);
    CellVelocity<dim>          flow(mapping, stokes_dofs, quadrature, mesh_velocity);
    const unsigned int         n = fe.n_dofs_per_cell(), n_q = quadrature.size();
    dealii::FullMatrix<double> local_matrix(n, n);
    dealii::Vector<double>     local_rhs(n);
    std::vector<dealii::types::global_dof_index> local_dofs(n);
    std::vector<dealii::Tensor<1, dim>>          grad_old(n_q);
    std::vector<double> T_old(n_q), T_older(n_q, 0.), laplacian_old(n_q), phi(n), u_grad_phi(n),
      laplacian_phi(n);
    const double theta = weights.theta, kappa = parameters.diffusivity,
                 H = parameters.internal_heating;

    matrix = 0;
    rhs    = 0;
    for (const auto &cell : dofs.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      values.reinit(cell);
      const auto &u = flow.at(cell, stokes_solution);
      values.get_function_values(old_ghosted, T_old);
      if (weights.a2 != 0)
        values.get_function_values(older_ghosted, T_older);
      values.get_function_gradients(old_ghosted, grad_old);
      if (supg)
        values.get_function_laplacians(old_ghosted, laplacian_old);

      const double tau = supg ? cell_supg_tau(cell, u, kappa, k) : 0.;
      const double nu  = entropy ? artificial_viscosity(cell_index(cell)) : 0.;
      local_matrix     = 0;
      local_rhs        = 0;
      for (unsigned int q = 0; q < n_q; ++q)
      {
        const double w = values.JxW(q);
        for (unsigned int i = 0; i < n; ++i)
        {
          phi[i]           = values.shape_value(i, q);
          u_grad_phi[i]    = u[q] * values.shape_grad(i, q);
          laplacian_phi[i] = supg ? dealii::trace(values.shape_hessian(i, q)) : 0.;
        }
        // The known part of the residual: the time difference's old
        // levels, the explicit share of advection, the heating.
        const double known = -(weights.a1 * T_old[q] + weights.a2 * T_older[q]) / dt -
                             (1 - theta) * (u[q] * grad_old[q]) + H;
        const double old_diffusion = supg ? (1 - theta) * kappa * laplacian_old[q] : 0.;
        for (unsigned int i = 0; i < n; ++i)
        {
          // Galerkin: the diffusion integrated by parts; SUPG: the strong
          // residual (a0 T + a1 T^n + a2 T^{n-1})/dt + u.grad T - kappa
          // Lap T - H, tested with tau u.grad phi_i; entropy viscosity:
          // the extra diffusion nu grad T . grad phi_i.
          const double test   = phi[i] + tau * u_grad_phi[i];
          const double upwind = tau * u_grad_phi[i];
          for (unsigned int j = 0; j < n; ++j)
            local_matrix(i, j) +=
              w * (test * (weights.a0 * phi[j] / dt + theta * u_grad_phi[j]) +
                   (theta * kappa + nu) * (values.shape_grad(i, q) * values.shape_grad(j, q)) -
                   upwind * theta * kappa * laplacian_phi[j]);
          local_rhs(i) += w * (test * known + upwind * old_diffusion -
                               (1 - theta) * kappa * (values.shape_grad(i, q) * grad_old[q]));
        }
      }
      cell->get_dof_indices(local_dofs);
      constraints.distribute_local_to_global(local_matrix, local_rhs, local_dofs, matrix, rhs);
    }
    matrix.compress(dealii::VectorOperation::add);
    rhs.compress(dealii::VectorOperation::add);
  }

  template <int dim>
  TemperatureReport
  TemperatureSolver<dim>::step(const unsigned int                                step,
                               const dealii::DoFHandler<dim>                    &stokes_dofs,
                               const dealii::TrilinosWrappers::MPI::BlockVector &stokes_solution,
                               const double                                      time,
                               const double                                      dt)
  {
    TemperatureReport report;
    try
    {
      report = solve_step(stokes_dofs, stokes_solution, time, dt);
    }
    catch (const Core::RunError &e)
    {
      throw Core::RunError("step " + std::to_string(step + 1) + ": " + e.what() +
                           ". The output of the previous step is kept");
    }
    std::ostringstream which;
    which << "the temperature of step " << step + 1 << " (t = " << time + dt << ")";
    check_finite(which.str(),
                 "check the temperature boundary conditions, the internal heating and the "
                 "time step. The output of the previous step is kept");
    return report;
  }

  template <int dim>
  TemperatureReport
  TemperatureSolver<dim>::solve_step(
    const dealii::DoFHandler<dim>                    &stokes_dofs,
    const dealii::TrilinosWrappers::MPI::BlockVector &stokes_solution,
    const double                                      time,
    const double                                      dt)
  {
    dealii::Timer timer;
    older_ghosted = old_ghosted;
    old_ghosted   = ghosted;
    const TimeWeights weights =
      TimeWeights::of(parameters.time_scheme, parameters.theta, dt, last_dt);
    if (parameters.stabilization == Stabilization::entropy_viscosity)
      // From T^n and T^{n-1}, which the last step joined.
      compute_entropy_viscosity(stokes_dofs, stokes_solution, last_dt);
    make_constraints(time + dt);
    assemble(stokes_dofs, stokes_solution, dt, weights);

    current = ghosted;
    constraints.set_zero(current);
    // The tolerance is relative to the right-hand side, but never below
    // what round-off allows in b - A x for this matrix and initial guess
    // (a tolerance under that floor cannot be met, and AztecOO's GMRES used
    // to abort with "loss of precision" there). deal.II's GMRES with right
    // preconditioning tests the true residual and reports non-convergence
    // only as SolverControl::NoConvergence.
    const double rhs_norm = rhs.l2_norm();
    const double floor    = 100. * std::numeric_limits<double>::epsilon() *
                         (rhs_norm + matrix.linfty_norm() * current.l2_norm());
    const double tolerance = std::max({parameters.solver_tolerance * rhs_norm, floor, 1e-300});
    using Vector           = dealii::TrilinosWrappers::MPI::Vector;
    const auto what        = [&]()
    {
      return "the temperature solve (GMRES with " + std::string(use_ilu ? "ILU(1)" : "AMG") +
             ") of the step to t = " + Core::format_number(time + dt);
    };
    dealii::SolverControl control(1000, tolerance);
    const auto            solve_with_ilu = [&]()
    {
      dealii::TrilinosWrappers::PreconditionILU ilu;
      ilu.initialize(matrix, dealii::TrilinosWrappers::PreconditionILU::AdditionalData(1));
      dealii::SolverGMRES<Vector> gmres(control,
                                        dealii::SolverGMRES<Vector>::AdditionalData(50, true));
      gmres.solve(matrix, current, rhs, ilu);
    };
    try
    {
      if (use_ilu)
        solve_with_ilu();
      else
      {
        // Algebraic multigrid first: robust where diffusion or the mass
        // term dominates. On the Galerkin matrix at cell Peclet numbers of
        // about 20 (no stabilisation, or an entropy viscosity that is small
        // almost everywhere; Blankenbach 1b on 32 x 32) its symmetric
        // Gauss-Seidel smoothing fails and GMRES stagnates, where ILU(1)
        // converges in about 10 iterations: after 200 iterations the step
        // is solved again with ILU(1), and so are the steps after it.
        dealii::TrilinosWrappers::PreconditionAMG                 amg;
        dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
        data.elliptic              = false;
        data.higher_order_elements = fe.degree > 1;
        data.smoother_sweeps       = 2;
        // Chebyshev smoothing assumes a symmetric positive definite
        // matrix; advection and the SUPG terms make this one nonsymmetric.
        data.smoother_type         = "symmetric Gauss-Seidel";
        data.aggregation_threshold = 0.02;
        amg.initialize(matrix, data);
        dealii::SolverControl       first(200, tolerance);
        dealii::SolverGMRES<Vector> gmres(first,
                                          dealii::SolverGMRES<Vector>::AdditionalData(50, true));
        try
        {
          gmres.solve(matrix, current, rhs, amg);
          control.check(first.last_step(), first.last_value());
        }
        catch (const dealii::SolverControl::NoConvergence &e)
        {
          use_ilu = true;
          if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
            std::cout << "Note: the temperature solve with AMG did not converge in " << e.last_step
                      << " iterations (step to t = " << time + dt
                      << "); this and the later steps use ILU(1)" << std::endl;
          current = ghosted;
          constraints.set_zero(current);
          solve_with_ilu();
        }
      }
    }
    catch (const dealii::SolverControl::NoConvergence &e)
    {
      throw Core::RunError(what() + " did not converge: " + std::to_string(e.last_step) +
                           " iterations, residual " + Core::format_number(e.last_residual) +
                           " (tolerance " + Core::format_number(control.tolerance()) +
                           "). Shorten the time step ('Time/Courant number'), check the "
                           "temperature boundary conditions, or loosen "
                           "'Temperature/Solver tolerance'");
    }
    catch (const dealii::ExceptionBase &e)
    {
      // A Trilinos or ML failure inside the preconditioner: its own words.
      std::ostringstream info;
      e.print_info(info);
      std::string message = info.str();
      while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
        message.pop_back();
      while (!message.empty() && std::isspace(static_cast<unsigned char>(message.front())))
        message.erase(message.begin());
      throw Core::RunError(what() + " failed (" + message +
                           "). Shorten the time step ('Time/Courant number') or loosen "
                           "'Temperature/Solver tolerance'");
    }
    constraints.distribute(current);
    ghosted            = current;
    dt_before_previous = previous_dt;
    previous_dt        = last_dt;
    last_dt            = dt;
    TemperatureReport report;
    report.iterations = control.last_step();
    if (parameters.stabilization == Stabilization::entropy_viscosity)
      report.max_artificial_viscosity = max_artificial_viscosity();
    report.seconds = timer.wall_time();
    return report;
  }

  template <int dim>
  void
  TemperatureSolver<dim>::undo_step()
  {
    // T^{n-2}, which older_ghosted held before the step, is not needed:
    // the next step sets older_ghosted from old_ghosted before reading it.
    ghosted     = old_ghosted;
    old_ghosted = older_ghosted;
    current     = ghosted;
    last_dt     = previous_dt;
    previous_dt = dt_before_previous;
  }

  template <int dim>
  double
  TemperatureSolver<dim>::change_since(const dealii::TrilinosWrappers::MPI::Vector &earlier) const
  {
    dealii::TrilinosWrappers::MPI::Vector difference(owned, comm);
    difference = current;
    dealii::TrilinosWrappers::MPI::Vector before(owned, comm);
    before = earlier;
    difference -= before;
    const double range = current.max() - current.min();
    const double scale = range > 0 ? range : std::max(current.linfty_norm(), 1e-300);
    return difference.linfty_norm() / scale;
  }

  template <int dim>
  void
  TemperatureSolver<dim>::values(
    const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
    const std::vector<dealii::Point<dim>>                           &reference,
    std::vector<double>                                             &T) const
  {
    const typename dealii::DoFHandler<dim>::active_cell_iterator c(&triangulation,
                                                                   cell->level(),
                                                                   cell->index(),
                                                                   &dofs);
    std::vector<double>                                          local(fe.n_dofs_per_cell());
    c->get_dof_values(ghosted, local.begin(), local.end());
    T.assign(reference.size(), 0.);
    for (unsigned int q = 0; q < reference.size(); ++q)
      for (unsigned int i = 0; i < local.size(); ++i)
        T[q] += local[i] * fe.shape_value(i, reference[q]);
  }

  template <int dim>
  void
  TemperatureSolver<dim>::prepare_for_repartition()
  {
    using Transfer =
      dealii::parallel::distributed::SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::Vector>;
    transfer = std::make_unique<Transfer>(dofs);
    transfer->prepare_for_coarsening_and_refinement(levels(ghosted, old_ghosted, older_ghosted));
    artificial_viscosity_ghosted = artificial_viscosity;
    cell_transfer                = std::make_unique<Transfer>(cell_dofs);
    cell_transfer->prepare_for_coarsening_and_refinement(artificial_viscosity_ghosted);
  }

  template <int dim>
  void
  TemperatureSolver<dim>::finish_repartition()
  {
    setup();
    read_levels(
      owned,
      comm,
      [this](std::vector<Vector *> out) { transfer->interpolate(out); },
      ghosted,
      old_ghosted,
      older_ghosted,
      current);
    transfer.reset();
    cell_transfer->interpolate(artificial_viscosity);
    cell_transfer.reset();
  }

  template <int dim>
  void
  TemperatureSolver<dim>::prepare_for_serialization()
  {
    using Transfer =
      dealii::parallel::distributed::SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::Vector>;
    transfer = std::make_unique<Transfer>(dofs);
    transfer->prepare_for_serialization(levels(ghosted, old_ghosted, older_ghosted));
    artificial_viscosity_ghosted = artificial_viscosity;
    cell_transfer                = std::make_unique<Transfer>(cell_dofs);
    cell_transfer->prepare_for_serialization(artificial_viscosity_ghosted);
  }

  template <int dim>
  void
  TemperatureSolver<dim>::deserialize(const double dt, const double before_dt)
  {
    using Transfer =
      dealii::parallel::distributed::SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::Vector>;
    Transfer reader(dofs);
    read_levels(
      owned,
      comm,
      [&reader](std::vector<Vector *> out) { reader.deserialize(out); },
      ghosted,
      old_ghosted,
      older_ghosted,
      current);
    Transfer cells(cell_dofs);
    cells.deserialize(artificial_viscosity);
    transfer.reset();
    cell_transfer.reset();
    last_dt     = dt;
    previous_dt = before_dt;
  }

  template <int dim>
  void
  TemperatureSolver<dim>::check_finite(const std::string &which, const std::string &advice) const
  {
    if (const auto bad = FE::find_non_finite(dof_handler(), solution()); bad.found)
    {
      std::ostringstream message;
      message << which << " has a NaN or Inf value in the cell centred at (" << bad.location
              << "); " << advice;
      throw Core::RunError(message.str());
    }
  }

  template class TemperatureSolver<2>;
  template class TemperatureSolver<3>;
} // namespace strata::Energy

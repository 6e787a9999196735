#include <strata/core/input_error.h>
#include <strata/core/parameter_printer.h>
#include <strata/fe/gauss_points.h>
#include <strata/output/particle_writer.h>
#include <strata/postprocess/solution_norms.h>
#include <strata/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace strata
{
  namespace
  {
    /**
     * Create the output folder on rank 0 and check that it is writable;
     * every rank throws the same InputError if not.
     */
    void
    prepare_output_directory(const std::string     &directory,
                             const Core::PrmReader &reader,
                             MPI_Comm               comm)
    {
      std::string problem;
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::error_code error;
          std::filesystem::create_directories(directory, error);
          const std::string probe = directory + "/.strata-write-test";
          std::ofstream     out(probe);
          out << "ok" << std::endl;
          if (error || !out)
            problem = "cannot create or write to the output directory '" +
                      directory + "'" +
                      (error ? " (" + error.message() + ")" : std::string());
          out.close();
          std::filesystem::remove(probe, error);
        }
      problem = dealii::Utilities::MPI::broadcast(comm, problem, 0);
      if (!problem.empty())
        Core::throw_input_error(reader, "Output directory", problem);
    }
  } // namespace

  template <int dim>
  Simulator<dim>::Simulator(const Parameters               &parameters,
                            const Core::PrmReader          &reader,
                            const dealii::ParameterHandler &resolved,
                            MPI_Comm                        comm)
    : parameters(parameters)
    , comm(comm)
    , pcout(std::cout, dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    , triangulation(comm)
    , scene(Scenes::make_scene<dim>(parameters.scene, reader))
    , dofs(triangulation, parameters.element.element)
    , statistics(parameters.run.output_directory + "/statistics.csv", comm)
    , fields(parameters.run.output_directory, comm)
    , pvd(parameters.run.output_directory + "/solution.pvd")
  {
    prepare_output_directory(parameters.run.output_directory, reader, comm);
    if (!parameters.postprocess.reference_nodal_velocity.empty())
      reference_velocity = std::make_unique<Postprocess::ReferenceVelocity<dim>>(
        parameters.postprocess.reference_nodal_velocity,
        reader,
        "Postprocess/Reference nodal velocity");
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::ofstream out(parameters.run.output_directory + "/parameters.prm");
        out << "# The fully resolved parameters of this run: every parameter,\n"
               "# with its default where the run changed it. Running strata on\n"
               "# this file repeats the run.\n\n";
        Core::print_documented_parameters(resolved, out);
      }
  }

  template <int dim>
  void
  Simulator<dim>::setup()
  {
    Mesh::create_box<dim>(parameters.scene.box, triangulation);
    dofs.distribute();
    dofs.make_constraints(scene.boundary, mapping, 0.);
    system.reinit(dofs, comm);

    double h_min = std::numeric_limits<double>::max();
    for (unsigned int d = 0; d < dim; ++d)
      h_min = std::min(h_min,
                       parameters.scene.box.extent[d] /
                         parameters.scene.box.n_cells(d));
    system.pressure_scaling = scene.reference_viscosity / h_min;
    system.augmentation     = parameters.solver.augmentation;

    solution.reinit(dofs.owned_partitioning(), comm);
    ghosted_solution.reinit(dofs.owned_partitioning(),
                            dofs.relevant_partitioning(),
                            comm);

    const unsigned int n_gauss = FE::velocity_degree(dofs.element()) + 1;
    if (parameters.swarm.enabled())
      {
        std::vector<bool> open(2 * dim);
        for (unsigned int id = 0; id < 2 * dim; ++id)
          open[id] = scene.boundary.kind[id] == FE::BoundaryKind::open;
        lagrangian = std::make_unique<Swarm::LagrangianPoints<dim>>(
          triangulation,
          mapping,
          dofs.dof_handler(),
          parameters.swarm,
          n_gauss,
          scene.material_at,
          open);
        const auto [lower, upper] = Mesh::box_corners<dim>(parameters.scene.box);
        census = lagrangian->generate(lower, upper);
        points = &lagrangian->points();
        triangulation.signals.weight.connect(
          [this](const auto &cell, const auto status) {
            return lagrangian->cell_weight(cell, status);
          });
      }
    else
      {
        gauss_points = std::make_unique<FE::GaussPoints<dim>>(mapping,
                                                              n_gauss,
                                                              scene.material_at);
        points       = gauss_points.get();
      }
    assembler = std::make_unique<Stokes::StokesAssembler<dim>>(dofs, mapping);
    solver    = std::make_unique<Stokes::StokesSolver<dim>>(dofs,
                                                         mapping,
                                                         parameters.solver);

    pcout << "Strata: " << dim << "D, " << FE::to_string(dofs.element())
          << ", " << triangulation.n_global_active_cells() << " cells, "
          << dofs.dof_handler().n_dofs() << " DoFs ("
          << dofs.n_velocity_dofs() << " velocity, " << dofs.n_pressure_dofs()
          << " pressure), " << dealii::Utilities::MPI::n_mpi_processes(comm)
          << " MPI rank(s)";
    if (scene.benchmark_name != "none")
      pcout << ", benchmark " << scene.benchmark_name;
    if (lagrangian)
      pcout << ", " << census.n_particles << " particles ("
            << Swarm::to_string(parameters.swarm.weights) << " weights)";
    pcout << std::endl;
  }

  template <int dim>
  Stokes::SolveReport
  Simulator<dim>::solve_stokes(const unsigned int step, const double time)
  {
    dofs.make_constraints(scene.boundary, mapping, time);

    Stokes::AssemblyInputs<dim> in;
    in.points           = points;
    in.material         = scene.material_model.get();
    in.gravity          = scene.gravity;
    in.averaging        = parameters.scene.materials.averaging;
    in.time             = time;
    in.current_solution = &ghosted_solution;
    dealii::Timer assembly_timer;
    if (lagrangian)
      lagrangian->points().reset_counters();
    assembler->assemble(in, system, &cell_fields);
    assembly_seconds = assembly_timer.wall_time();
    report_fallback_cells(step);

    const auto report = solver->solve(system,
                                      !scene.boundary.has_open_boundary(),
                                      solution);
    ghosted_solution = solution;

    if (!std::isfinite(report.relative_residual))
      throw Core::RunError("the Stokes solution of step " +
                           std::to_string(step) +
                           " contains NaN or Inf values; check the material "
                           "properties and boundary conditions");
    if (report.removed_inconsistency > 1e-6)
      pcout << "Warning: the prescribed boundary velocities have a net "
               "flux through the closed box ("
            << report.removed_inconsistency
            << " of the continuity right-hand side); incompressible flow "
               "cannot satisfy them and the solver used the nearest "
               "consistent data. Open a boundary or balance the fluxes."
            << std::endl;
    return report;
  }

  template <int dim>
  double
  Simulator<dim>::time_step(const double time) const
  {
    const auto &run = parameters.run;
    double      dt  = run.fixed_time_step > 0 ?
                        run.fixed_time_step :
                        run.courant_number * last_crossing_time;
    if (run.max_time_step > 0)
      dt = std::min(dt, run.max_time_step);
    if (run.end_time > 0)
      dt = std::min(dt, run.end_time - time);
    if (!std::isfinite(dt))
      dt = 0;
    return dt;
  }

  template <int dim>
  void
  Simulator<dim>::postprocess(const unsigned int         step,
                              const double               time,
                              const double               dt,
                              const Stokes::SolveReport &report,
                              const bool                 write_fields)
  {
    const auto velocity =
      Postprocess::velocity_statistics(dofs, mapping, ghosted_solution);
    last_crossing_time = velocity.min_crossing_time;

    statistics.set("step", step);
    statistics.set("time", time);
    statistics.set("dt", dt);
    statistics.set("dofs", static_cast<double>(dofs.dof_handler().n_dofs()));
    statistics.set("outer_iterations", report.outer_iterations);
    statistics.set("inner_iterations", report.inner_iterations);
    statistics.set("residual", report.relative_residual);
    statistics.set("converged", report.converged ? 1. : 0.);
    statistics.set("vrms", velocity.vrms);
    statistics.set("max_velocity", velocity.max_speed);
    if (lagrangian)
      {
        statistics.set("particles", static_cast<double>(census.n_particles));
        statistics.set("particles_min_per_cell", census.min_per_cell);
        statistics.set("particles_mean_per_cell", census.mean_per_cell);
        statistics.set("particles_max_per_cell", census.max_per_cell);
        statistics.set("particles_added", static_cast<double>(census.added));
        statistics.set("particles_split", static_cast<double>(census.split));
        statistics.set("particles_removed", static_cast<double>(census.removed));
        statistics.set("particles_lost", static_cast<double>(census.lost));
        statistics.set("particles_from_layout",
                       static_cast<double>(census.from_layout));
        statistics.set("particle_advect_seconds", census.advect_seconds);
        statistics.set("particle_sort_seconds", census.sort_seconds);
        statistics.set("particle_control_seconds", census.control_seconds);
        statistics.set("particle_weights_seconds",
                       dealii::Utilities::MPI::max(lagrangian->points().fit_seconds(), comm));
        statistics.set("cells_inexact_weights",
                       static_cast<double>(dealii::Utilities::MPI::sum(
                         lagrangian->points().n_inexact_cells(), comm)));
      }
    if (reference_velocity)
      statistics.set("velocity_error",
                     reference_velocity->error(dofs, mapping, ghosted_solution));
    if (step == 0 && parameters.postprocess.write_nodal_velocity)
      Postprocess::write_nodal_velocity(dofs,
                                        mapping,
                                        ghosted_solution,
                                        parameters.run.output_directory +
                                          "/nodal_velocity.csv");
    if (scene.exact_solution)
      {
        const auto e = Postprocess::error_norms(dofs,
                                                mapping,
                                                ghosted_solution,
                                                *scene.exact_solution);
        statistics.set("u_L1", e.u_L1);
        statistics.set("u_L2", e.u_L2);
        statistics.set("p_L1", e.p_L1);
        statistics.set("p_L2", e.p_L2);
      }
    if (step == 0)
      statistics.set("setup_seconds", setup_seconds);
    statistics.set("assembly_seconds", assembly_seconds);
    statistics.set("preconditioner_seconds", report.setup_seconds);
    statistics.set("solve_seconds", report.solve_seconds);
    statistics.set("wall_seconds", wall_clock.wall_time());
    dealii::Utilities::System::MemoryStats memory;
    dealii::Utilities::System::get_memory_stats(memory);
    statistics.set("peak_memory_MB",
                   dealii::Utilities::MPI::max(memory.VmHWM / 1024., comm));
    statistics.write_row();

    if (write_fields && parameters.output.write_fields)
      {
        const std::string &dir = parameters.run.output_directory;
        pvd.add(time, 0, fields.write(step, time, dofs, mapping, ghosted_solution, cell_fields));
        if (lagrangian)
          pvd.add(time,
                  1,
                  Output::write_particles(lagrangian->swarm(), dir, step, time, comm));
        if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
          pvd.write();
      }

    std::ostringstream line;
    line << "step " << std::setw(4) << step << "  t " << std::setw(10)
         << std::setprecision(4) << time << "  dt " << std::setw(10) << dt
         << "  solver " << std::setw(3) << report.outer_iterations << " ("
         << report.inner_iterations << " inner, residual "
         << std::setprecision(2) << std::scientific << report.relative_residual
         << std::defaultfloat << ")  vrms " << std::setprecision(5)
         << velocity.vrms << "  wall " << std::fixed << std::setprecision(1)
         << wall_clock.wall_time() << " s" << std::defaultfloat;
    pcout << line.str() << std::endl;
  }

  template <int dim>
  void
  Simulator<dim>::run()
  {
    wall_clock.restart();
    setup();
    setup_seconds = wall_clock.wall_time();
    const auto  &run  = parameters.run;
    double       time = 0, dt = 0;
    unsigned int step = 0;
    while (true)
      {
        const auto report = solve_stokes(step, time);

        // Decide whether this is the last step before writing it.
        const bool steps_done = run.max_steps > 0 && step >= run.max_steps;
        const bool time_done  = run.end_time > 0 ?
                                  time >= run.end_time * (1 - 1e-12) :
                                  run.max_steps == 0;
        const bool last = steps_done || time_done;

        // Always write a step whose solve failed, so that it can be seen.
        postprocess(step,
                    time,
                    dt,
                    report,
                    last || !report.converged ||
                      step % parameters.output.interval == 0);

        if (!report.converged)
          {
            std::ostringstream message;
            message << "the Stokes solve of step " << step << " (t = " << time
                    << ") did not converge: " << report.outer_iterations
                    << " iterations, relative residual "
                    << report.relative_residual << " (tolerance "
                    << parameters.solver.tolerance
                    << "). Raise 'Stokes solver/Maximum iterations', check "
                       "the viscosity contrast (try 'Materials/Viscosity "
                       "averaging = harmonic'), or set 'Stokes solver/On "
                       "nonconvergence = warn'";
            if (parameters.solver.stop_on_failure)
              throw Core::RunError(message.str() +
                                   ". The output of this step was written.");
            pcout << "Warning: " << message.str() << std::endl;
          }
        if (last)
          break;

        // The step size needs this step's velocity (set by postprocess).
        dt = time_step(time);
        if (lagrangian)
          {
            const auto [lower, upper] = Mesh::box_corners<dim>(parameters.scene.box);
            census = lagrangian->move(ghosted_solution, dt, lower, upper);
            const unsigned int interval = parameters.swarm.repartition_interval;
            if (interval > 0 && (step + 1) % interval == 0)
              repartition(time + dt);
          }
        if (dt <= 0 && run.end_time > 0)
          throw Core::RunError("the time step at step " + std::to_string(step) +
                               " is zero (nothing moves and no 'Fixed time "
                               "step' is set), so 'End time' cannot be reached");
        time += dt;
        ++step;
      }
    pcout << "Output in " << run.output_directory
          << "/ (statistics.csv, solution.pvd, parameters.prm)" << std::endl;
  }

  template <int dim>
  void
  Simulator<dim>::repartition(const double time)
  {
    if (dealii::Utilities::MPI::n_mpi_processes(comm) == 1)
      return;
    auto &handler = lagrangian->swarm().handler();
    handler.prepare_for_coarsening_and_refinement();
    triangulation.repartition();
    handler.unpack_after_coarsening_and_refinement();

    dofs.distribute();
    dofs.make_constraints(scene.boundary, mapping, time);
    system.reinit(dofs, comm);
    solution.reinit(dofs.owned_partitioning(), comm);
    ghosted_solution.reinit(dofs.owned_partitioning(),
                            dofs.relevant_partitioning(),
                            comm);
    lagrangian->points().geometry_changed();
  }

  template <int dim>
  void
  Simulator<dim>::report_fallback_cells(const unsigned int step) const
  {
    if (!lagrangian)
      return;
    const auto  &local = lagrangian->points().fallback_cells();
    const auto   n     = dealii::Utilities::MPI::sum(local.size(), comm);
    if (n == 0)
      return;
    const auto firsts = dealii::Utilities::MPI::all_gather(
      comm, local.empty() ? std::vector<dealii::Point<dim>>() :
                            std::vector<dealii::Point<dim>>{local.front()});
    for (const auto &f : firsts)
      if (!f.empty())
        {
          pcout << "Warning: step " << step << ": " << n
                << " cell(s) had no particles at assembly (the first centred "
                   "at "
                << f.front()
                << "); they were integrated with Gauss points and the initial "
                   "material layout. Raise 'Particles/Minimum particles per "
                   "cell' or lower the Courant number."
                << std::endl;
          break;
        }
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace strata

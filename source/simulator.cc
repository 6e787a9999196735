#include <strata/checkpoint/stop_signal.h>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/core/parameter_printer.h>
#include <strata/fe/gauss_points.h>
#include <strata/postprocess/solution_check.h>
#include <strata/simulator.h>
#include <strata/stokes/history_update.h>

#include <deal.II/base/mpi.h>

#include <cstdio>
#include <limits>
#include <sstream>

namespace strata
{
  namespace
  {
    /**
     * The outward velocity of each face with a prescribed normal velocity
     * (such faces move, and the mesh follows), checked to be uniform over
     * the face.
     */
    template <int dim>
    std::vector<std::function<double(double)>>
    moving_faces(const Scenes::Scene<dim>     &scene,
                 const Mesh::BoxParameters    &box,
                 const Core::PrmReader        &reader)
    {
      const auto [lower, upper] = Mesh::box_corners<dim>(box);
      std::vector<std::function<double(double)>> velocity(2 * dim);
      for (unsigned int id = 0; id < 2 * dim; ++id)
        {
          if (scene.boundary.kind[id] != FE::BoundaryKind::normal_velocity)
            continue;
          const unsigned int normal = id / 2;
          auto               f      = scene.boundary.function[id];
          // The face centre and corners.
          std::vector<dealii::Point<dim>> points(1, 0.5 * (lower + upper));
          for (unsigned int c = 0; c < (1u << dim); ++c)
            {
              dealii::Point<dim> x;
              for (unsigned int d = 0; d < dim; ++d)
                x[d] = ((c >> d) & 1) ? upper[d] : lower[d];
              points.push_back(x);
            }
          for (auto &x : points)
            x[normal] = (id % 2 == 0) ? lower[normal] : upper[normal];
          f->set_time(0);
          const double v0 = f->value(points[0]);
          for (const auto &x : points)
            if (std::abs(f->value(x) - v0) > 1e-12 * (1 + std::abs(v0)))
              Core::throw_input_error(
                reader,
                "Boundary conditions/" + Mesh::face_key(id, dim) + " velocity",
                "must be uniform over the face: a face with a prescribed normal "
                "velocity moves, and the mesh follows it as a box (use 'velocity' "
                "for in- or outflow through a fixed face)");
          const dealii::Point<dim> centre = points[0];
          velocity[id] = [f, centre](const double t) {
            f->set_time(t);
            return f->value(centre);
          };
        }
      return velocity;
    }
  } // namespace

  template <int dim>
  Simulator<dim>::Simulator(const Parameters               &parameters,
                            const Core::PrmReader          &reader,
                            const dealii::ParameterHandler &resolved,
                            MPI_Comm                        comm,
                            const bool                      resume,
                            const bool                      memory_check)
    : parameters(parameters)
    , reader(reader)
    , resolved(resolved)
    , comm(comm)
    , resume_requested(resume)
    , pcout(std::cout, dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    , triangulation(comm)
    , properties(Swarm::make_property_layout(parameters.swarm,
                                             dim,
                                             Scenes::history_fields(parameters.scene, dim)))
    , scene(Scenes::make_scene<dim>(parameters.scene,
                                    reader,
                                    parameters.swarm.enabled() ? &properties : nullptr))
    , dofs(triangulation, parameters.element.element)
    , box(std::make_unique<Mesh::MovingBox<dim>>(parameters.scene.box,
                                                 moving_faces(scene, parameters.scene.box, reader)))
    , statistics(parameters.run.output_directory + "/statistics.csv", comm)
    , fields(parameters.run.output_directory, comm)
    , pvd(parameters.run.output_directory + "/solution.pvd")
    , checkpoints(parameters.run.output_directory + "/checkpoints",
                  parameters.checkpoint.n_slots,
                  comm)
  {
    // Nothing is written here: a fresh run writes from run() on, after
    // prepare_output(); a resumed run once its checkpoint is accepted.
    if (!parameters.postprocess.reference_nodal_velocity.empty())
      reference_velocity = std::make_unique<Postprocess::ReferenceVelocity<dim>>(
        parameters.postprocess.reference_nodal_velocity,
        reader,
        "Postprocess/Reference nodal velocity");
    if (parameters.temperature.enabled && box->moves())
      Core::throw_input_error(reader,
                              "Temperature/Model temperature",
                              "is true in a scene whose box faces move; the temperature "
                              "on a moving mesh needs the mesh velocity in its advection "
                              "term, which Strata does not have yet");
    if (parameters.temperature.enabled)
      temperature = std::make_unique<Energy::TemperatureSolver<dim>>(
        parameters.temperature,
        triangulation,
        mapping,
        FE::velocity_degree(parameters.element.element),
        reader);
    const auto &pp = parameters.postprocess;
    if (!pp.tracer_names.empty())
      {
        std::vector<dealii::Point<dim>> points;
        for (const auto &x : pp.tracer_points)
          {
            dealii::Point<dim> p;
            for (unsigned int d = 0; d < dim; ++d)
              {
                p[d] = x[d];
                const auto &b = parameters.scene.box;
                if (!(x[d] >= b.origin[d] && x[d] <= b.origin[d] + b.extent[d]))
                  Core::throw_input_error(reader,
                                          "Postprocess/Tracer points",
                                          "has a point outside the box (coordinate " +
                                            std::to_string(d) + " = " + std::to_string(x[d]) +
                                            ")");
              }
            points.push_back(p);
          }
        tracers = std::make_unique<Postprocess::Tracers<dim>>(
          pp.tracer_names, points, parameters.run.output_directory + "/tracers.csv", comm);
      }
    check_memory(memory_check);
  }

  template <int dim>
  void
  Simulator<dim>::apply_timed_changes(const double time)
  {
    const auto &changes = parameters.scene.timed.changes;
    bool        changed = false;
    while (next_change < changes.size() && changes[next_change].time <= time * (1 + 1e-12))
      {
        pcout << "t = " << time << ": timed change '" << changes[next_change].text << "'"
              << std::endl;
        ++next_change;
        changed = true;
      }
    if (changed)
      scene.material_model = Scenes::make_material_model<dim>(
        changes[next_change - 1].materials, parameters.swarm.enabled() ? &properties : nullptr);
  }

  template <int dim>
  Energy::TemperatureAt<dim>
  Simulator<dim>::temperature_at() const
  {
    if (!temperature)
      return {};
    const Energy::TemperatureSolver<dim> *t = temperature.get();
    return [t](const auto &cell, const auto &reference, auto &values) {
      t->values(cell, reference, values);
    };
  }

  template <int dim>
  Stokes::HistoryInputs<dim>
  Simulator<dim>::history_inputs(const double time) const
  {
    Stokes::HistoryInputs<dim> in;
    in.points            = points;
    in.averaging         = parameters.scene.materials.averaging;
    in.time              = time;
    in.elastic_time_step = elastic_time_step();
    in.temperature       = temperature_at();
    return in;
  }

  template <int dim>
  double
  Simulator<dim>::elastic_time_step() const
  {
    const double dte = parameters.scene.materials.elastic_time_step;
    return dte > 0 ? dte : parameters.run.fixed_time_step;
  }

  template <int dim>
  void
  Simulator<dim>::setup()
  {
    Mesh::create_box<dim>(parameters.scene.box, triangulation, scene.refinement_levels);
    setup_modules(true);
  }

  template <int dim>
  void
  Simulator<dim>::setup_modules(const bool fresh_start)
  {
    dofs.distribute();
    dofs.make_constraints(scene.boundary, mapping, 0.);
    system.reinit(dofs, comm);

    double h_min = std::numeric_limits<double>::max();
    for (unsigned int d = 0; d < dim; ++d)
      h_min = std::min(h_min,
                       parameters.scene.box.extent[d] / parameters.scene.box.n_cells(d));
    h_min /= double(1u << parameters.scene.box.max_extra_levels());
    system.pressure_scaling = scene.reference_viscosity / h_min;
    system.augmentation     = parameters.solver.augmentation;

    solution.reinit(dofs.owned_partitioning(), comm);
    ghosted_solution.reinit(dofs.owned_partitioning(), dofs.relevant_partitioning(), comm);

    const unsigned int n_gauss = FE::velocity_degree(dofs.element()) + 1;
    if (parameters.swarm.enabled())
      {
        std::vector<bool> open(2 * dim);
        for (unsigned int id = 0; id < 2 * dim; ++id)
          open[id] = scene.boundary.kind[id] == FE::BoundaryKind::open;
        lagrangian = std::make_unique<Swarm::LagrangianPoints<dim>>(triangulation,
                                                                    mapping,
                                                                    dofs.dof_handler(),
                                                                    parameters.swarm,
                                                                    n_gauss,
                                                                    scene.material_at,
                                                                    open,
                                                                    properties,
                                                                    scene.initial_history);
        if (fresh_start)
          census = lagrangian->generate(box->lower(), box->upper());
        points = &lagrangian->points();
        triangulation.signals.weight.connect([this](const auto &cell, const auto status) {
          return lagrangian->cell_weight(cell, status);
        });
      }
    else
      {
        gauss_points =
          std::make_unique<FE::GaussPoints<dim>>(mapping, n_gauss, scene.material_at);
        points = gauss_points.get();
      }
    if (temperature)
      {
        temperature->setup();
        if (fresh_start)
          {
            temperature->initialize();
            // A bad expression would otherwise show first as a NaN velocity,
            // naming the wrong field.
            if (const auto bad = Postprocess::find_non_finite(temperature->dof_handler(),
                                                              temperature->solution());
                bad.found)
              {
                std::ostringstream message;
                message << "the initial temperature has a NaN or Inf value in the cell "
                           "centred at ("
                        << bad.location << "); check 'Temperature/Initial temperature' and "
                        << "'Temperature/Fixed temperature' (a division by zero, or the root "
                           "or logarithm of a negative number?)";
                throw Core::RunError(message.str());
              }
          }
      }
    assembler = std::make_unique<Stokes::StokesAssembler<dim>>(dofs, mapping);
    solver = std::make_unique<Stokes::StokesSolver<dim>>(dofs, mapping, parameters.solver);

    pcout << "Strata: " << dim << "D, " << FE::to_string(dofs.element()) << ", "
          << triangulation.n_global_active_cells() << " cells, "
          << dofs.dof_handler().n_dofs() << " DoFs (" << dofs.n_velocity_dofs()
          << " velocity, " << dofs.n_pressure_dofs() << " pressure), "
          << dealii::Utilities::MPI::n_mpi_processes(comm) << " MPI rank(s)";
    if (scene.benchmark_name != "none")
      pcout << ", benchmark " << scene.benchmark_name;
    if (lagrangian)
      {
        // What each particle stores: only what the scene's physics needs.
        pcout << ", " << census.n_particles << " particles ("
              << Swarm::to_string(parameters.swarm.weights) << " weights; "
              << properties.n_properties() << " properties:";
        for (const auto &name : properties.names())
          pcout << " " << name;
        pcout << ")";
      }
    if (temperature)
      pcout << ", temperature Q" << temperature->dof_handler().get_fe().degree << " ("
            << temperature->dof_handler().n_dofs() << " DoFs)";
    // Estimated before the mesh existed (check_memory()).
    char memory[128];
    std::snprintf(memory,
                  sizeof(memory),
                  ", estimated memory %.3g GB of %.3g GB available per rank",
                  memory_estimate.bytes_per_rank / 1e9,
                  available_memory.bytes / 1e9);
    pcout << memory << std::endl;
  }

  template <int dim>
  StepReport
  Simulator<dim>::solve(const unsigned int step, const double time)
  {
    dofs.make_constraints(scene.boundary, mapping, time);

    Stokes::AssemblyInputs<dim> in;
    in.points            = points;
    in.material          = scene.material_model.get();
    in.gravity           = scene.gravity;
    in.averaging         = parameters.scene.materials.averaging;
    in.time              = time;
    in.current_solution  = &ghosted_solution;
    in.elastic_time_step = elastic_time_step();
    in.temperature       = temperature_at();
    in.buoyancy          = {parameters.temperature.thermal_expansion,
                            parameters.temperature.reference_density,
                            parameters.temperature.reference_temperature};

    const bool         nonlinear = scene.material_model->is_nonlinear();
    const unsigned int max_iterations =
      nonlinear ? parameters.nonlinear.max_iterations : 1;
    const bool null_space =
      !scene.boundary.has_open_boundary() && !scene.material_model->is_compressible();

    StepReport report;
    assembly_seconds = 0;
    for (unsigned int iteration = 1; iteration <= max_iterations; ++iteration)
      {
        dealii::Timer assembly_timer;
        if (lagrangian)
          lagrangian->points().reset_counters();
        assembler->assemble(in, system, &cell_fields);
        assembly_seconds += assembly_timer.wall_time();
        report_fallback_cells(step);

        const dealii::TrilinosWrappers::MPI::Vector previous = solution.block(0);
        try
          {
            report.linear = solver->solve(system, null_space, solution);
          }
        catch (const Core::RunError &e)
          {
            throw Core::RunError("step " + std::to_string(step) + " (t = " +
                                 Core::format_number(time) + "): " + e.what());
          }
        report.outer_total += report.linear.outer_iterations;
        report.inner_total += report.linear.inner_iterations;
        ghosted_solution = solution;

        if (const auto bad = Postprocess::find_non_finite(dofs.dof_handler(), ghosted_solution);
            bad.found || !std::isfinite(report.linear.relative_residual))
          {
            std::ostringstream message;
            message << "the Stokes solution of step " << step << " (t = " << time << ") has a "
                    << "NaN or Inf value";
            if (bad.found)
              message << " in the " << (bad.component < dim ? "velocity" : "pressure")
                      << ", in the cell centred at (" << bad.location << ")";
            message << "; check the material properties, the boundary conditions and the "
                       "expressions there. The output of the previous step is kept";
            throw Core::RunError(message.str());
          }
        if (!nonlinear)
          break;

        dealii::TrilinosWrappers::MPI::Vector change = solution.block(0);
        change -= previous;
        const double norm      = solution.block(0).l2_norm();
        report.nonlinear_change = norm > 0 ? change.l2_norm() / norm : 0.;
        report.nonlinear_iterations = iteration;
        std::ostringstream h;
        h.precision(3);
        h << (report.nonlinear_history.empty() ? "" : ";") << report.nonlinear_change;
        report.nonlinear_history += h.str();
        report.nonlinear_converged = report.nonlinear_change < parameters.nonlinear.tolerance;
        if (report.nonlinear_converged)
          break;
      }

    // The yield flags of the particles describe the solution now written
    // (their history advances later, with the same solution).
    if (lagrangian)
      Stokes::record_particle_yield_state(
        dofs, ghosted_solution, lagrangian->swarm(), *scene.material_model, history_inputs(time));

    if (report.linear.removed_inconsistency > 1e-6)
      pcout << "Warning: the prescribed boundary velocities have a net flux through "
               "the closed box ("
            << report.linear.removed_inconsistency
            << " of the continuity right-hand side); incompressible flow cannot satisfy "
               "them and the solver used the nearest consistent data. Open a boundary, "
               "balance the fluxes, or give a material a bulk viscosity."
            << std::endl;
    return report;
  }

  template <int dim>
  double
  Simulator<dim>::time_step(const double time)
  {
    const auto &run = parameters.run;
    if (speeds_from_failed_solve)
      {
        if (last_speed_step == dealii::numbers::invalid_unsigned_int && run.fixed_time_step <= 0)
          throw Core::RunError(
            "the solve at t = " + Core::format_number(time) +
            " did not converge, and no earlier solve did, so there is no velocity to take "
            "the time step from ('On nonconvergence = warn' lets the run go on, but not "
            "with a step chosen from an unconverged velocity). Make the first solve "
            "converge, or set 'Time/Fixed time step'");
        pcout << "Note: the solve at t = " << time
              << " did not converge; the next time step is taken from the velocity of "
              << (last_speed_step == dealii::numbers::invalid_unsigned_int ?
                    std::string("no solve (the fixed step)") :
                    "step " + std::to_string(last_speed_step))
              << ", the last that converged" << std::endl;
      }
    double      dt =
      run.fixed_time_step > 0 ? run.fixed_time_step : run.courant_number * last_crossing_time;
    if (run.max_time_step > 0)
      dt = std::min(dt, run.max_time_step);
    // Two caps, each announced the first time it acts and counted in
    // statistics.csv ('capped_time_steps'):
    // - with particles, a fixed step that would carry them across more than
    //   one cell is cut to Courant number 1 (the limit 'Time/Courant
    //   number' has with particles);
    // - in every scene a step carries the fastest point at most a quarter
    //   of the box's shortest side: flow and temperature are coupled
    //   explicitly (one Stokes solve per step), and longer steps make the
    //   coupled solution oscillate or diverge without any solver failing
    //   (Blankenbach 1a on 16 x 16 at Courant number 100: Nu off by 47%).
    auto cap = [&](const double limit, const std::string &why) {
      if (!(dt > limit))
        return;
      if (capped_steps == 0)
        pcout << "Note: at t = " << time << " the time step " << dt << " would carry the "
              << why << "; steps are capped at " << limit
              << " while the flow is this fast (the count of capped steps is in "
                 "statistics.csv, 'capped_time_steps')"
              << std::endl;
      ++capped_steps;
      dt = limit;
    };
    if (lagrangian && run.fixed_time_step > 0 && last_crossing_time > 0)
      cap(last_crossing_time,
          "fastest particles " + Core::format_number(dt / last_crossing_time) +
            " cells (Courant number 1 is the most particles allow)");
    if (last_max_speed > 0)
      {
        double side = std::numeric_limits<double>::max();
        for (unsigned int d = 0; d < dim; ++d)
          side = std::min(side, box->upper()[d] - box->lower()[d]);
        cap(0.25 * side / last_max_speed,
            "fastest point " + Core::format_number(dt * last_max_speed / side) +
              " of the box's shortest side (a quarter is the most the explicit coupling "
              "of the flow and the step allows)");
      }
    // Land on the time of the next timed change.
    const auto &changes = parameters.scene.timed.changes;
    if (next_change < changes.size() && changes[next_change].time > time &&
        time + dt * (1 + 1e-3) >= changes[next_change].time)
      dt = changes[next_change].time - time;
    // The stored elastic stress advances by dt/dte of an elastic step
    // (eq. 30): the advection step never exceeds dte.
    if (parameters.scene.materials.any_elastic() && elastic_time_step() > 0)
      dt = std::min(dt, elastic_time_step());
    // Reach the end time exactly, without a sliver of a last step (a step
    // of round-off length would make the temperature system singular).
    if (run.end_time > 0 && time + dt * (1 + 1e-3) >= run.end_time)
      dt = run.end_time - time;
    if (!std::isfinite(dt))
      dt = 0;
    return dt;
  }

  template <int dim>
  void
  Simulator<dim>::advance(const unsigned int step, const double time, const double dt)
  {
    if (tracers)
      tracers->advance(dofs.dof_handler(), mapping, ghosted_solution, dt);
    if (temperature)
      {
        try
          {
            temperature_report =
              temperature->step(dofs.dof_handler(), ghosted_solution, time, dt);
          }
        catch (const Core::RunError &e)
          {
            throw Core::RunError("step " + std::to_string(step + 1) + ": " + e.what() +
                                 ". The output of the previous step is kept");
          }
        if (const auto bad =
              Postprocess::find_non_finite(temperature->dof_handler(), temperature->solution());
            bad.found)
          {
            std::ostringstream message;
            message << "the temperature of step " << step + 1 << " (t = " << time + dt
                    << ") has a NaN or Inf value in the cell centred at (" << bad.location
                    << "); check the temperature boundary conditions, the internal heating "
                       "and the time step. The output of the previous step is kept";
            throw Core::RunError(message.str());
          }
      }
    if (!lagrangian)
      {
        if (box->moves())
          {
            const auto [lower, upper] = box->next(time, dt);
            box->move_to(triangulation, lower, upper);
            assembler->geometry_changed();
            static_cast<FE::GaussPoints<dim> &>(*gauss_points).geometry_changed();
          }
        return;
      }
    Stokes::update_particle_history(dofs,
                                    ghosted_solution,
                                    lagrangian->swarm(),
                                    *scene.material_model,
                                    history_inputs(time),
                                    dt);
    const auto [lower, upper] = box->next(time, dt);
    std::function<void()> move_mesh;
    if (box->moves())
      move_mesh = [&, lower = lower, upper = upper]() {
        box->move_to(triangulation, lower, upper);
      };
    census = lagrangian->move(ghosted_solution, dt, lower, upper, move_mesh);
    if (box->moves())
      assembler->geometry_changed();

    const unsigned int interval = parameters.swarm.repartition_interval;
    if (interval > 0 && (step + 1) % interval == 0)
      repartition(time + dt);
  }

  template <int dim>
  void
  Simulator<dim>::repartition(const double time)
  {
    if (dealii::Utilities::MPI::n_mpi_processes(comm) == 1)
      return;
    auto &handler = lagrangian->swarm().handler();
    handler.prepare_for_coarsening_and_refinement();
    if (temperature)
      temperature->prepare_for_repartition();
    // The coarse-mesh vertices moved with the rest, so the cells p4est
    // rebuilds are already in the moved geometry.
    triangulation.repartition();
    handler.unpack_after_coarsening_and_refinement();
    if (temperature)
      temperature->finish_repartition();

    dofs.distribute();
    dofs.make_constraints(scene.boundary, mapping, time);
    system.reinit(dofs, comm);
    solution.reinit(dofs.owned_partitioning(), comm);
    ghosted_solution.reinit(dofs.owned_partitioning(), dofs.relevant_partitioning(), comm);
    lagrangian->points().geometry_changed();
    assembler->geometry_changed();
  }

  template <int dim>
  StepReport
  Simulator<dim>::solve_or_checkpoint(const unsigned int step, const double time, const double dt)
  {
    if (!parameters.checkpoint.on_signal)
      return solve(step, time);
    // The step's initial guess, for a checkpoint of the state before the
    // step if a signal interrupts the solve (Checkpoint::StopSignal).
    const dealii::TrilinosWrappers::MPI::BlockVector initial_guess = solution;
    try
      {
        return solve(step, time);
      }
    catch (const Checkpoint::Interrupted &e)
      {
        solution         = initial_guess;
        ghosted_solution = solution;
        pcout << "The " << e.what() << " of step " << step << " was interrupted" << std::endl;
        write_checkpoint(step, time, dt);
        throw Checkpoint::Stopped(
          std::string("stopped by ") +
          Checkpoint::StopSignal::name(Checkpoint::StopSignal::received()) + " during step " +
          std::to_string(step) + " (its " + e.what() + " was interrupted) with a checkpoint of "
          "the state before it (t = " + std::to_string(time) + "); continue with --resume");
      }
  }

  template <int dim>
  void
  Simulator<dim>::run()
  {
    wall_clock.restart();
    const auto  &run  = parameters.run;
    double       time = 0, dt = 0;
    unsigned int step = 0;
    if (resume_requested)
      resume(step, time, dt);
    else
      {
        prepare_output(false);
        setup();
      }
    setup_seconds = wall_clock.wall_time();
    const auto &checkpoint = parameters.checkpoint;
    if (checkpoint.on_signal)
      Checkpoint::StopSignal::install(dealii::Utilities::MPI::this_mpi_process(comm) == 0);
    double last_checkpoint = 0;
    while (true)
      {
        Checkpoint::StopSignal::set_step(step);
        apply_timed_changes(time);
        const StepReport report = solve_or_checkpoint(step, time, dt);

        const bool steps_done = run.max_steps > 0 && step >= run.max_steps;
        const bool time_done =
          run.end_time > 0 ? time >= run.end_time * (1 - 1e-12) : run.max_steps == 0;
        const bool steady = parameters.run.steady_tolerance > 0 && steady_steps >= 10;
        const bool last   = steps_done || time_done || steady;
        const bool failed = !report.linear.converged || !report.nonlinear_converged;

        // Always write a step whose solve failed, so that it can be seen.
        postprocess(step, time, dt, report,
                    last || failed || step % parameters.output.interval == 0);

        if (!report.linear.converged)
          {
            std::ostringstream message;
            message << "the Stokes solve of step " << step << " (t = " << time
                    << ") did not converge: " << report.linear.outer_iterations
                    << " iterations, relative residual " << report.linear.relative_residual
                    << " (tolerance " << parameters.solver.tolerance << ")";
            if (!report.linear.stop_reason.empty())
              message << "; it stopped because " << report.linear.stop_reason;
            message << ". ";
            if (report.linear.iteration_limit)
              message << "Raise 'Stokes solver/Maximum iterations', ";
            else
              message << "More iterations will not help: ";
            message << "check the viscosity contrast (";
            if (parameters.scene.materials.averaging != Rheology::Averaging::harmonic)
              message << "try 'Materials/Viscosity averaging = harmonic', or ";
            message << "bound it with 'Materials/Minimum viscosity' and "
                       "'Materials/Maximum viscosity'";
            if (parameters.scene.materials.any_plastic())
              message << "; yielding materials can weaken without bound: give "
                         "'Materials/Minimum viscosity'";
            message << "), or set 'Stokes solver/On nonconvergence = warn'";
            if (parameters.solver.stop_on_failure)
              throw Core::RunError(message.str() + ". The output of this step was written.");
            pcout << "Warning: " << message.str() << std::endl;
          }
        if (!report.nonlinear_converged)
          {
            std::ostringstream message;
            message << "the nonlinear iterations of step " << step << " (t = " << time
                    << ") did not converge: velocity change " << report.nonlinear_change
                    << " after " << report.nonlinear_iterations << " iterations (tolerance "
                    << parameters.nonlinear.tolerance << "; history " << report.nonlinear_history
                    << "). Raise 'Nonlinear solver/Maximum iterations', shorten the time "
                       "step, or set 'Nonlinear solver/On nonconvergence = warn'";
            if (parameters.nonlinear.stop_on_failure)
              throw Core::RunError(message.str() + ". The output of this step was written.");
            pcout << "Warning: " << message.str() << std::endl;
          }
        if (last)
          {
            if (steady && !time_done && !steps_done)
              pcout << "Steady state at t = " << time << " (step " << step
                    << "): the relative rates of change stayed below "
                    << parameters.run.steady_tolerance << " for 10 steps" << std::endl;
            break;
          }

        // The step size needs this step's velocity (set by postprocess).
        dt = time_step(time);
        if (dt <= 0 && run.end_time > 0)
          throw Core::RunError("the time step at step " + std::to_string(step) +
                               " is zero (nothing moves and no 'Fixed time step' is set), "
                               "so 'End time' cannot be reached");
        advance(step, time, dt);
        time += dt;
        ++step;
        Checkpoint::StopSignal::set_step(step);

        // Checkpoints after a complete step; the triggers agree on all ranks.
        const bool stop = checkpoint.on_signal && Checkpoint::StopSignal::requested(comm);
        const bool by_steps =
          checkpoint.step_interval > 0 && step % checkpoint.step_interval == 0;
        const bool by_wall =
          checkpoint.wall_interval > 0 &&
          dealii::Utilities::MPI::broadcast(comm,
                                            wall_clock.wall_time() - last_checkpoint >=
                                              checkpoint.wall_interval,
                                            0);
        if (stop || by_steps || by_wall)
          {
            write_checkpoint(step, time, dt);
            last_checkpoint = wall_clock.wall_time();
          }
        if (stop)
          throw Checkpoint::Stopped(
            std::string("stopped by ") +
            Checkpoint::StopSignal::name(Checkpoint::StopSignal::received()) +
            " after step " + std::to_string(step - 1) + " (t = " + std::to_string(time) +
            ") with a checkpoint; continue with --resume");
      }
    if (temperature && parameters.temperature.write_final)
      temperature->write_nodal(run.output_directory + "/temperature.csv");
    pcout << "Output in " << run.output_directory
          << "/ (statistics.csv, solution.pvd, parameters.prm)" << std::endl;
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace strata

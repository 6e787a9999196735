#include <cmath>
#include <deal.II/base/mpi.h>
#include <limits>
#include <strata/checkpoint/stop_signal.h>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/core/parsed_function.h>
#include <strata/fe/gauss_points.h>
#include <strata/run_output.h>
#include <strata/scenes/moving_faces.h>
#include <strata/simulator.h>
#include <strata/stokes/history_update.h>
#include <strata/stokes/velocity_multigrid.h>

namespace strata
{
  namespace
  {
    std::vector<double>
    change_times(const Scenes::TimedChangesParameters &timed)
    {
      std::vector<double> times;
      for (const auto &c : timed.changes)
        times.push_back(c.time);
      return times;
    }

    /** Geometric multigrid needs the levels' DoFs on every rank and at
     * most one level between cells that share a vertex. */
    bool
    geometric_multigrid(const Parameters &parameters)
    {
      return parameters.solver.velocity_preconditioner ==
             Stokes::SolverParameters::VelocityPreconditioner::geometric_multigrid;
    }

    template <int dim>
    typename dealii::Triangulation<dim>::MeshSmoothing
    mesh_smoothing(const Parameters &parameters)
    {
      return geometric_multigrid(parameters) ?
               dealii::Triangulation<dim>::limit_level_difference_at_vertices :
               dealii::Triangulation<dim>::none;
    }

    template <int dim>
    typename dealii::parallel::distributed::Triangulation<dim>::Settings
    mesh_settings(const Parameters &parameters)
    {
      using Tria = dealii::parallel::distributed::Triangulation<dim>;
      return geometric_multigrid(parameters) ? Tria::construct_multigrid_hierarchy :
                                               Tria::default_setting;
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
      , triangulation(comm, mesh_smoothing<dim>(parameters), mesh_settings<dim>(parameters))
      , properties(Swarm::make_property_layout(parameters.swarm,
                                               dim,
                                               Scenes::history_fields(parameters.scene, dim)))
      , scene(Scenes::make_scene<dim>(parameters.scene,
                                      reader,
                                      parameters.swarm.enabled() ? &properties : nullptr))
      , dofs(triangulation, parameters.element.element)
      , box(std::make_unique<Mesh::MovingBox<dim>>(
          parameters.scene.box,
          Scenes::moving_face_velocities(scene, parameters.scene.box, reader)))
      , time_stepper(parameters.run,
                     parameters.swarm.enabled(),
                     parameters.scene.materials.any_elastic() ? elastic_time_step() : 0.,
                     change_times(parameters.scene.timed),
                     [this](const std::string &note) { pcout << note << std::endl; })
      , steady_state(parameters.run.steady_tolerance)
      , statistics(parameters.run.output_directory + "/statistics.csv", comm)
      , fields(parameters.run.output_directory, comm)
      , pvd(parameters.run.output_directory + "/solution.pvd")
      , checkpoints(parameters.run.output_directory + "/checkpoints",
                    parameters.checkpoint.n_slots,
                    comm)
      , checkpoint_schedule(parameters.checkpoint, comm)
  {
    // Nothing is written here: a fresh run writes from run() on, after
    // prepare_output(); a resumed run once its checkpoint is accepted.
    if (!parameters.postprocess.reference_nodal_velocity.empty())
      reference_velocity = std::make_unique<Postprocess::ReferenceVelocity<dim>>(
        parameters.postprocess.reference_nodal_velocity,
        reader,
        "Postprocess/Reference nodal velocity");
    std::vector<bool> free_faces(2 * dim, false);
    bool              any_free = false;
    for (unsigned int id = 0; id < 2 * dim; ++id)
      if (parameters.scene.boundary.kind[id] == FE::BoundaryKind::free_surface)
        free_faces[id] = any_free = true;
    if (any_free)
    {
      free_surface              = std::make_unique<Mesh::FreeSurface<dim>>(triangulation,
                                                              parameters.free_surface,
                                                              free_faces);
      const auto [lower, upper] = Mesh::box_corners<dim>(parameters.scene.box);
      initial_topography =
        Core::make_parsed_function<dim>(parameters.free_surface.initial_topography,
                                        1,
                                        parameters.scene.materials.constants,
                                        reader,
                                        "Free surface/Initial topography",
                                        upper);
      if (parameters.free_surface.surface_load != "0")
        surface_load = Core::make_parsed_function<dim>(parameters.free_surface.surface_load,
                                                       1,
                                                       parameters.scene.materials.constants,
                                                       reader,
                                                       "Free surface/Surface load",
                                                       upper);
    }
    if (parameters.temperature.enabled && parameters.temperature.coupling_iterations > 1)
      time_stepper.iterate_coupling();
    if (parameters.temperature.enabled)
      temperature = std::make_unique<Energy::TemperatureSolver<dim>>(parameters.temperature,
                                                                     triangulation,
                                                                     mapping,
                                                                     FE::velocity_degree(
                                                                       parameters.element.element),
                                                                     reader);
    tracers = Postprocess::make_tracers<dim>(parameters.postprocess,
                                             parameters.scene.box,
                                             parameters.run.output_directory + "/tracers.csv",
                                             reader,
                                             comm);
    // Estimated before the mesh exists, refused before it is built.
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    memory_estimate =
      estimate_memory<dim>(parameters,
                           scene.refinement_levels,
                           parameters.swarm.enabled() ? properties.n_properties() : 0,
                           n_ranks);
    available_memory = Core::available_memory(comm);
    if (memory_check)
      refuse_if_too_large<dim>(memory_estimate, available_memory, parameters, reader, n_ranks);
  }

  template <int dim>
  bool
  Simulator<dim>::apply_timed_changes(const double time)
  {
    const auto &changes = parameters.scene.timed.changes;
    const auto  due     = time_stepper.due_changes(time);
    for (const unsigned int c : due)
      pcout << "t = " << time << ": timed change '" << changes[c].text << "'" << std::endl;
    if (!due.empty())
      scene.material_model =
        Scenes::make_material_model<dim>(changes[due.back()].materials,
                                         parameters.swarm.enabled() ? &properties : nullptr);
    return !due.empty();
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
    in.temperature       = temperature ? temperature->field_at() : FE::FieldAt<dim>();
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
    if (free_surface)
    {
      const auto [lower, upper] = Mesh::box_corners<dim>(parameters.scene.box);
      free_surface->raise_initial_topography([this](const dealii::Point<dim> &x)
                                             { return initial_topography->value(x); },
                                             lower[dim - 1],
                                             upper[dim - 1]);
      free_surface->setup();
    }
    setup_modules(true);
    for (unsigned int k = 0; k < parameters.adaptivity.initial_steps; ++k)
    {
      adapt(0., true);
      // The initial temperature on the new cells, not its interpolation.
      if (temperature)
        temperature->initialize();
      pcout << "Initial adaptation " << k + 1 << ": " << adaptation.cells_after << " cells ("
            << adaptation.refined << " refined, " << adaptation.coarsened << " coarsened)"
            << std::endl;
    }
    if (lagrangian && parameters.adaptivity.initial_steps > 0)
      census = lagrangian->generate(box->lower(), box->upper());
  }

  template <int dim>
  void
  Simulator<dim>::setup_modules(const bool fresh_start)
  {
    dofs.distribute();
    dofs.make_constraints(scene.boundary, mapping, 0.);
    if (geometric_multigrid(parameters) && !system.multigrid)
      system.multigrid = std::make_unique<Stokes::VelocityMultigrid<dim>>(mapping,
                                                                          scene.boundary,
                                                                          parameters.solver);
    system.reinit(dofs, comm);

    system.pressure_scaling =
      scene.reference_viscosity / parameters.scene.box.smallest_cell_side(dim);
    system.augmentation = parameters.solver.augmentation;
    system.cell_schur_complement =
      parameters.solver.schur_approximation ==
      Stokes::SolverParameters::SchurApproximation::cell_schur_complement;

    solution.reinit(dofs.owned_partitioning(), comm);
    ghosted_solution.reinit(dofs.owned_partitioning(), dofs.relevant_partitioning(), comm);

    const unsigned int n_gauss = FE::velocity_degree(dofs.element()) + 1;
    if (parameters.swarm.enabled())
    {
      // Particles are held in the box except at open faces and free
      // surfaces (where they are held below the moved surface).
      std::vector<bool> open(2 * dim), surface(2 * dim);
      for (unsigned int id = 0; id < 2 * dim; ++id)
      {
        surface[id] = scene.boundary.kind[id] == FE::BoundaryKind::free_surface;
        open[id]    = scene.boundary.kind[id] == FE::BoundaryKind::open || surface[id];
      }
      lagrangian = std::make_unique<Swarm::LagrangianPoints<dim>>(triangulation,
                                                                  mapping,
                                                                  dofs.dof_handler(),
                                                                  parameters.swarm,
                                                                  n_gauss,
                                                                  scene.material_at,
                                                                  open,
                                                                  surface,
                                                                  properties,
                                                                  scene.initial_history);
      if (fresh_start)
        census = lagrangian->generate(box->lower(), box->upper());
      points = &lagrangian->points();
      triangulation.signals.weight.connect([this](const auto &cell, const auto status)
                                           { return lagrangian->cell_weight(cell, status); });
    }
    else
    {
      gauss_points = std::make_unique<FE::GaussPoints<dim>>(mapping, n_gauss, scene.material_at);
      points       = gauss_points.get();
    }
    if (temperature)
    {
      temperature->setup();
      if (fresh_start)
        temperature->initialize();
    }
    assembler =
      std::make_unique<Stokes::StokesAssembler<dim>>(dofs, mapping, parameters.solver.reuse_matrix);
    // The mesh-motion hook: what caches the cells' geometry refreshes it
    // when the mesh moves (Mesh::MovingBox fires the signal) or changes.
    mesh_moved = triangulation.signals.mesh_movement.connect(
      [this]()
      {
        assembler->geometry_changed();
        if (gauss_points)
          gauss_points->geometry_changed();
      });
    solver = std::make_unique<Stokes::StokesSolver<dim>>(dofs, mapping, parameters.solver);
    nonlinear_solver = std::make_unique<Stokes::NonlinearSolver<dim>>(parameters.nonlinear,
                                                                      dofs,
                                                                      *assembler,
                                                                      *solver,
                                                                      system);
    if (parameters.checkpoint.on_signal)
    {
      // A signal during a long solve abandons the step (a checkpoint of
      // the state before it is written): Checkpoint::StopSignal.
      using Checkpoint::StopSignal;
      solver->set_interruption_check(StopSignal::interruption_check(comm, "Stokes solve"));
      nonlinear_solver->set_interruption_check(
        StopSignal::interruption_check(comm, "nonlinear iterations"));
    }

    make_postprocessors();
    print_banner();
  }

  template <int dim>
  StepReport
  Simulator<dim>::solve(const unsigned int step, const double time)
  {
    const StepReport report = solve_flow(step, time);
    // The yield flags of the particles describe the solution now written
    // (their history advances later, with the same solution).
    if (lagrangian)
      Stokes::record_particle_yield_state(dofs,
                                          ghosted_solution,
                                          lagrangian->swarm(),
                                          *scene.material_model,
                                          history_inputs(time));
    return report;
  }

  template <int dim>
  StepReport
  Simulator<dim>::solve_flow(const unsigned int step, const double time)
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
    in.temperature       = temperature ? temperature->field_at() : FE::FieldAt<dim>();
    in.buoyancy          = {parameters.temperature.thermal_expansion,
                            parameters.temperature.reference_density,
                            parameters.temperature.reference_temperature};

    if (free_surface && parameters.free_surface.theta > 0)
    {
      in.surface.faces    = free_surface->faces();
      in.surface.theta_dt = parameters.free_surface.theta * surface_step_length();
    }
    if (surface_load)
    {
      surface_load->set_time(time);
      in.load.faces    = free_surface->faces();
      in.load.pressure = [this](const dealii::Point<dim> &x) { return surface_load->value(x); };
    }

    const bool null_space =
      !scene.boundary.has_open_boundary() && !scene.material_model->is_compressible();
    std::function<void()> before_assembly, after_assembly;
    if (lagrangian)
    {
      // The weights are fitted before each assembly (only where the
      // particles or the mesh changed); the assembly only reads them.
      // Their time counts from the particles' move (reset there).
      before_assembly = [this]() { lagrangian->points().fit_all(); };
      after_assembly  = [this, step]()
      { lagrangian->warn_about_fallback_cells(step, pcout.get_stream(), pcout.is_active()); };
    }
    const StepReport report = nonlinear_solver->solve(in,
                                                      scene.material_model->is_nonlinear(),
                                                      null_space,
                                                      step,
                                                      time,
                                                      solution,
                                                      ghosted_solution,
                                                      &cell_fields,
                                                      before_assembly,
                                                      after_assembly);
    assembly_seconds        = report.assembly_seconds;
    return report;
  }

  template <int dim>
  double
  Simulator<dim>::time_step(const double time)
  {
    return time_stepper.next(time, shortest_box_side());
  }

  template <int dim>
  double
  Simulator<dim>::shortest_box_side() const
  {
    double side = std::numeric_limits<double>::max();
    for (unsigned int d = 0; d < dim; ++d)
      side = std::min(side, box->upper()[d] - box->lower()[d]);
    return side;
  }

  template <int dim>
  double
  Simulator<dim>::advance(const unsigned int step, const double time, double dt)
  {
    // The mesh's velocity over the step first, which the temperature's
    // advection subtracts (the free surface moves with the velocity at
    // the start of the step); then the temperature, since the coupling
    // may shorten the step.
    prepare_mesh_velocity(step, time, dt, true);
    if (temperature)
      dt = step_temperature(step, time, dt);
    if (tracers)
      tracers->advance(dofs.dof_handler(), mapping, ghosted_solution, dt);
    // What moves with the flow moved with the velocity at the start of the
    // step; the next solve starts from the coupling's last velocity.
    const auto take_initial_guess = [this]()
    {
      if (!next_initial_guess)
        return;
      solution         = *next_initial_guess;
      ghosted_solution = solution;
      next_initial_guess.reset();
    };
    if (!lagrangian)
    {
      // A free surface's motion includes that of the box faces.
      if (free_surface)
        move_free_surface(step, time, dt);
      else if (box->moves())
      {
        const auto [lower, upper] = box->next(time, dt);
        box->move_to(triangulation, lower, upper);
      }
      take_initial_guess();
      return dt;
    }
    Stokes::update_particle_history(dofs,
                                    ghosted_solution,
                                    lagrangian->swarm(),
                                    *scene.material_model,
                                    history_inputs(time),
                                    dt);
    auto [lower, upper]           = box->next(time, dt);
    auto [mesh_lower, mesh_upper] = mesh_extent();
    std::function<void()> move_mesh;
    if (box->moves())
      move_mesh = [&, lower = lower, upper = upper]()
      { box->move_to(triangulation, lower, upper); };
    if (free_surface)
    {
      // The stage points may reach the highest point of the surface; the
      // particles are not held below the box top (the free face counts
      // as open to the advection) but put back under the moved surface.
      // Its motion includes that of the box faces.
      upper[dim - 1] = mesh_upper[dim - 1];
      move_mesh      = [this, step, time, dt]() { move_free_surface(step, time, dt); };
    }
    // An adaptation due at the next step comes between the particles'
    // sorting and their population control, which then serves the new cells.
    std::function<void()> change_mesh;
    if (adaptation_due(step + 1))
      change_mesh = [this, t = time + dt]() { adapt(t); };
    Swarm::StageVelocity velocity =
      last_dt > 0 ? Swarm::StageVelocity(ghosted_solution, solution, last_solution, last_dt) :
                    Swarm::StageVelocity(ghosted_solution);
    census =
      lagrangian->move(velocity, dt, mesh_lower, mesh_upper, lower, upper, move_mesh, change_mesh);
    take_initial_guess();

    // An adaptation at the next step repartitions too (and its viscosity
    // criterion reads the cells of the last assembly).
    const unsigned int interval = parameters.swarm.repartition_interval;
    if (interval > 0 && (step + 1) % interval == 0 && !adaptation_due(step + 1))
      repartition(time + dt);
    return dt;
  }

  template <int dim>
  void
  Simulator<dim>::watch_velocity_reversals(const unsigned int step,
                                           const double       time,
                                           const double       dt,
                                           const bool         restart)
  {
    if (!lagrangian || !parameters.scene.materials.any_elastic())
      return;
    const auto &u = solution.block(0);
    if (restart || last_velocity.size() != u.size())
    {
      last_velocity = u;
      last_velocity_change.clear();
      velocity_reversals.reset();
      return;
    }
    dealii::TrilinosWrappers::MPI::Vector change = u;
    change -= last_velocity;
    last_velocity = u;
    if (last_velocity_change.size() == change.size())
    {
      const double norm = change.l2_norm();
      const double rms  = norm / std::sqrt(static_cast<double>(change.size()));
      if (norm > 1e-6 * u.l2_norm() && rms * dt > 1e-12 * shortest_box_side())
        velocity_reversals.observe(change * last_velocity_change,
                                   norm,
                                   last_velocity_change.l2_norm());
      else
        velocity_reversals.reset();
    }
    last_velocity_change = change;
    if (velocity_reversals.unstable())
      throw Core::RunError(
        "the velocity's change from step to step reversed direction and grew at each of the "
        "last three steps (step " +
        std::to_string(step) + ", t = " + Core::format_number(time) +
        "): the stored elastic stress, carried from one step to the next, overshoots. It does "
        "where materials are far weaker than the elastic ones' resistance over a step (shear "
        "modulus times 'Materials/Elastic time step'). Take advection steps shorter than the "
        "elastic step ('Time/Fixed time step' or 'Time/Maximum time step' a quarter of "
        "'Materials/Elastic time step' or less: each step then moves the stored stress by that "
        "fraction of its change), stiffen the weakest materials, or use a coarser mesh; the "
        "extension scene with surroundings of viscosity 1 is stable with a quarter, not with "
        "equal steps (doc/extension.md)");
  }

  template <int dim>
  void
  Simulator<dim>::keep_last_velocity(const unsigned int step, const double dt, const bool changed)
  {
    last_dt = 0;
    if (!lagrangian ||
        parameters.swarm.advection_velocity != Swarm::AdvectionVelocity::extrapolated ||
        step == 0 || dt <= 0 || changed)
      return;
    // The solution before the solve is what a checkpoint keeps (written
    // after the step, with dt), so that a resumed run extrapolates from
    // the same velocity. It is on the mesh of this step's solve (changed
    // meshes carried it along).
    last_solution.reinit(solution, true);
    last_solution = solution;
    last_dt       = dt;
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
      prepare_output(parameters, reader, resolved, checkpoints, tracers != nullptr, false, comm);
      setup();
    }
    setup_seconds          = wall_clock.wall_time();
    const auto &checkpoint = parameters.checkpoint;
    if (checkpoint.on_signal)
      Checkpoint::StopSignal::install(dealii::Utilities::MPI::this_mpi_process(comm) == 0);
    while (true)
    {
      Checkpoint::StopSignal::set_step(step);
      const bool changed = apply_timed_changes(time);
      keep_last_velocity(step, dt, changed);
      const StepReport report = solve_or_checkpoint(step, time, dt);

      const bool finished = time_stepper.finished(step, time);
      const bool steady   = steady_state.reached();
      const bool last     = finished || steady;
      const bool failed   = !report.linear.converged || !report.nonlinear_converged;

      // Always write a step whose solve failed, so that it can be seen.
      postprocess(step, time, dt, report, last || failed || step % parameters.output.interval == 0);

      Stokes::act_on_report(report,
                            step,
                            time,
                            parameters.solver,
                            parameters.nonlinear,
                            parameters.scene.materials.averaging == Rheology::Averaging::harmonic,
                            parameters.scene.materials.any_plastic(),
                            pcout.get_stream(),
                            pcout.is_active());
      watch_velocity_reversals(step, time, dt, changed);
      if (last)
      {
        if (steady && !finished)
          pcout << "Steady state at t = " << time << " (step " << step
                << "): since t = " << steady_state.window_start()
                << " the mean relative rates of change stayed below "
                << parameters.run.steady_tolerance << " (a window of at least "
                << steady_state.required_steps() << " steps and "
                << 100 * steady_state.required_fraction() << "% of the time run)" << std::endl;
        break;
      }

      // The step size needs this step's velocity (set by postprocess).
      adaptation    = Mesh::AdaptationReport();
      adapt_seconds = 0;
      dt            = advance(step, time, time_step(time));
      time += dt;
      ++step;
      Checkpoint::StopSignal::set_step(step);
      // With particles the adaptation was part of their move (advance()).
      if (!lagrangian && adaptation_due(step))
        adapt(time);

      // Checkpoints after a complete step; the triggers agree on all ranks.
      const auto due = checkpoint_schedule.after_step(step, wall_clock.wall_time());
      if (due.write)
      {
        write_checkpoint(step, time, dt);
        checkpoint_schedule.written(wall_clock.wall_time());
      }
      if (due.stop)
        throw Checkpoint::Stopped(Checkpoint::Schedule::stop_message(step, time));
    }
    if (temperature && parameters.temperature.write_final)
      temperature->write_nodal(run.output_directory + "/temperature.csv");
    pcout << "Output in " << run.output_directory
          << "/ (statistics.csv, solution.pvd, parameters.prm)" << std::endl;
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace strata

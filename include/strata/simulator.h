#pragma once

#include <boost/signals2/connection.hpp>
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/mapping_q1.h>
#include <functional>
#include <memory>
#include <strata/checkpoint/checkpoint_store.h>
#include <strata/checkpoint/run_checkpoint.h>
#include <strata/checkpoint/schedule.h>
#include <strata/core/prm_reader.h>
#include <strata/core/reversal_monitor.h>
#include <strata/core/steady_state.h>
#include <strata/core/system_memory.h>
#include <strata/core/time_stepper.h>
#include <strata/energy/temperature_solver.h>
#include <strata/fe/gauss_points.h>
#include <strata/fe/integration_points.h>
#include <strata/fe/stokes_dofs.h>
#include <strata/memory_estimate.h>
#include <strata/mesh/free_surface.h>
#include <strata/mesh/moving_box.h>
#include <strata/output/field_writer.h>
#include <strata/output/pvd_series.h>
#include <strata/output/statistics_table.h>
#include <strata/parameters.h>
#include <strata/postprocess/nodal_velocity.h>
#include <strata/postprocess/postprocessors.h>
#include <strata/postprocess/tracers.h>
#include <strata/scenes/scene.h>
#include <strata/stokes/history_update.h>
#include <strata/stokes/nonlinear_solver.h>
#include <strata/stokes/stokes_assembler.h>
#include <strata/stokes/stokes_solver.h>
#include <strata/stokes/stokes_system.h>
#include <strata/swarm/lagrangian_points.h>
#include <strata/swarm/property_layout.h>
#include <string>

namespace strata
{
  /** What the Stokes solve of one step did, nonlinear iterations included. */
  using StepReport = Stokes::NonlinearReport;

  /**
   * The thin orchestrator of a run: it owns the modules, calls them in the
   * order of a time step and passes each only what it needs.
   *
   * A step: constraints at t, assembly at the integration points and Stokes
   * solve (repeated for nonlinear laws), statistics and output, the time
   * step, the history of the particles, particle motion with the mesh
   * following moving faces.
   */
  template <int dim>
  class Simulator
  {
  public:
    Simulator(const Parameters               &parameters,
              const Core::PrmReader          &reader,
              const dealii::ParameterHandler &resolved,
              MPI_Comm                        comm,
              bool                            resume       = false,
              bool                            memory_check = true);

    /**
     * Run to the end; with resume, from the newest valid checkpoint.
     * Throws Checkpoint::Stopped after the checkpoint of a stop on signal.
     */
    void
    run();

  private:
    void
    setup();

    /** Assemble and solve at @p time (Picard iterations if nonlinear);
     * record the particles' yield state of the solution. */
    StepReport
    solve(unsigned int step, double time);

    /** Assemble and solve the flow at @p time, nothing else (solve(), and
     * the iterations of the coupling). */
    StepReport
    solve_flow(unsigned int step, double time);

    /** The temperature step of length @p dt from @p time: one solve with
     * the velocity at the start of the step, or the iterations of flow and
     * temperature to their fixed point (repeated with shorter steps until
     * they converge). Returns the length of the step taken; the Stokes
     * solution is again that at the start of the step, and the last
     * iterate is kept in next_initial_guess. */
    double
    step_temperature(unsigned int step, double time, double dt);

    /**
     * On a moving mesh (moving box faces, a free surface): give the
     * temperature the mesh velocity of the step from @p time by @p dt (of
     * the flow now if @p dt is 0); for a free surface, compute that
     * velocity, which includes the motion of the box faces. With
     * @p observe (the velocity the mesh will move with), the free surface
     * watches it for reversals (free_surface_velocity()); without (the
     * same step shortened, or the heat flow of a step), not.
     */
    void
    prepare_mesh_velocity(unsigned int step, double time, double dt, bool observe);

    /**
     * solve(); if a signal interrupts it (Checkpoint::Interrupted from the
     * Krylov or Picard loop), write a checkpoint of the state before the
     * step instead and throw Checkpoint::Stopped.
     */
    StepReport
    solve_or_checkpoint(unsigned int step, double time, double dt);

    /** The postprocessors the scene needs, reading the run's objects. */
    void
    make_postprocessors();

    /** One line on rank 0: dimension, element, cells, DoFs, ranks,
     * particles and what they store, temperature, estimated memory. */
    void
    print_banner() const;

    /** Statistics row, progress line and (when due) field output. */
    void
    postprocess(unsigned int      step,
                double            time,
                double            dt,
                const StepReport &report,
                bool              write_fields);

    /** The next time step from the Courant condition or the fixed step,
     * capped (and the caps counted) where it would be too long. */
    double
    time_step(double time);

    /** The step the free surface takes after the next solve, for its
     * stabilisation: the fixed step, else the last step taken. */
    double
    surface_step_length() const;

    /** The corners of the region the mesh covers now: the box, up to
     * the highest point of a free surface. */
    std::pair<dealii::Point<dim>, dealii::Point<dim>>
    mesh_extent() const;

    /** The shortest side of the box now. */
    double
    shortest_box_side() const;

    /** Advance the temperature, the particles' history, move them (and
     * the mesh) by @p dt or, where the coupling of flow and temperature
     * asked for it, a shorter step: returns the step taken. */
    double
    advance(unsigned int step, double time, double dt);

    /**
     * With elastic materials: stop (RunError naming step @p step, time
     * @p time) when the velocity's change from step to step reversed and
     * grew three steps running (Core::ReversalMonitor; a change counts
     * above 1e-6 of the velocity and, over the step @p dt that led here,
     * moving points by more than 1e-12 of the box on average, above
     * round-off at rest): the explicit coupling of the stored stress
     * overshooting (doc/extension.md). @p restart: no comparison across
     * this step (a timed change of materials).
     */
    void
    watch_velocity_reversals(unsigned int step, double time, double dt, bool restart);

    /** The free surface's velocity for step @p step (from @p time, of
     * length @p dt); a RunError naming the step if the surface sloshes. */
    void
    free_surface_velocity(unsigned int step, double time, double dt);

    /** Move the free surface by step @p step (from @p time, of length
     * @p dt); a RunError naming the step if that inverted cells. */
    void
    move_free_surface(unsigned int step, double time, double dt);

    /** With `Particles/Advection velocity = extrapolated`: keep the
     * solution before step @p step's solve (the last solve's, @p dt
     * before), for the particles' stages of this step; none at the first
     * step and where a timed change (@p changed) makes the velocity jump. */
    void
    keep_last_velocity(unsigned int step, double dt, bool changed);

    /** Rebalance cells and particles over the ranks; rebuild the DoFs. */
    void
    repartition(double time);

    /**
     * The adaptivity hook: change the mesh with @p change (repartitioning
     * now; refinement and coarsening later) and carry what lives on the
     * cells across it (particles, temperature, Stokes solution), then
     * rebuild the DoFs, constraints, matrices and geometry caches for
     * @p time.
     */
    void
    change_mesh(const std::function<void()> &change, double time);

    /** Whether the mesh adapts at the start of step @p step. */
    bool
    adaptation_due(unsigned int step) const;

    /** Refine and coarsen the mesh by the scene's criteria at @p time and
     * carry the particles, the temperature and the solution across
     * (simulator_adaptivity.cc, doc/adaptivity.md); @p from_layout: the
     * material interface from the initial layout, not the particles. */
    void
    adapt(double time, bool from_layout = false);

    /** Switch to the materials of the timed changes due at @p time;
     * whether any was. */
    bool
    apply_timed_changes(double time);


    /** What the particle history is updated with at @p time. */
    Stokes::HistoryInputs<dim>
    history_inputs(double time) const;

    /** The elastic time step dte. */
    double
    elastic_time_step() const;

    /** The run's objects that a checkpoint keeps. */
    Checkpoint::RunState<dim>
    run_state();

    /** A checkpoint of the state at the start of step @p step (time
     * @p time, reached by a step @p dt; checkpoint/run_checkpoint.h). */
    void
    write_checkpoint(unsigned int step, double time, double dt);

    /** Instead of setup(): the state of the newest valid checkpoint. The
     * checkpoint and the parameters are accepted before anything is
     * written into the output directory. */
    void
    resume(unsigned int &step, double &time, double &dt);

    /** setup() after the mesh exists: DoFs, vectors, particles, solvers. */
    void
    setup_modules(bool generate_particles);

    const Parameters &parameters;
    /** For messages naming a parameter's file and line (it outlives the
     * Simulator). */
    const Core::PrmReader          &reader;
    const dealii::ParameterHandler &resolved;
    MPI_Comm                        comm;
    const bool                      resume_requested;
    dealii::ConditionalOStream      pcout;
    dealii::Timer                   wall_clock;

    dealii::parallel::distributed::Triangulation<dim> triangulation;
    const dealii::MappingQ1<dim>                      mapping;
    const Swarm::PropertyLayout                       properties;
    Scenes::Scene<dim>                                scene;
    FE::StokesDofs<dim>                               dofs;
    Stokes::StokesSystem<dim>                         system;
    std::unique_ptr<Mesh::MovingBox<dim>>             box;
    /** The free surface, when a face is one (null otherwise), its initial
     * topography and the step it takes next (the stabilisation's). */
    std::unique_ptr<Mesh::FreeSurface<dim>> free_surface;
    std::unique_ptr<dealii::Function<dim>>  initial_topography;
    /** Free surface/Surface load (none: no load). */
    std::unique_ptr<dealii::Function<dim>>        surface_load;
    double                                        surface_step = 0;
    std::unique_ptr<FE::GaussPoints<dim>>         gauss_points;
    std::unique_ptr<Swarm::LagrangianPoints<dim>> lagrangian;
    /** gauss_points, or the particles of lagrangian. */
    FE::IntegrationPointSource<dim>              *points = nullptr;
    std::unique_ptr<Stokes::StokesAssembler<dim>> assembler;
    std::unique_ptr<Stokes::StokesSolver<dim>>    solver;
    std::unique_ptr<Stokes::NonlinearSolver<dim>> nonlinear_solver;
    dealii::TrilinosWrappers::MPI::BlockVector    solution, ghosted_solution;
    /** The last solve's solution and the step since (keep_last_velocity;
     * last_dt = 0: none). */
    dealii::TrilinosWrappers::MPI::BlockVector           last_solution;
    double                                               last_dt = 0;
    Stokes::CellMaterialFields                           cell_fields;
    Swarm::Census                                        census;
    std::unique_ptr<Postprocess::ReferenceVelocity<dim>> reference_velocity;
    std::unique_ptr<Postprocess::Tracers<dim>>           tracers;
    /** The temperature field, when the scene has one. */
    std::unique_ptr<Energy::TemperatureSolver<dim>> temperature;
    Energy::TemperatureReport                       temperature_report;

    /** Step lengths, caps and the timed changes applied. */
    Core::TimeStepper        time_stepper;
    Core::SteadyState        steady_state;
    Output::StatisticsTable  statistics;
    Output::FieldWriter<dim> fields;
    Output::PvdSeries        pvd;
    double                   setup_seconds = 0, assembly_seconds = 0;
    /** The adaptation at the start of this step (zero if none). */
    Mesh::AdaptationReport adaptation;
    double                 adapt_seconds = 0;
    /** Wall seconds of the run before its checkpoint (a resumed run). */
    double                      wall_offset = 0;
    Checkpoint::CheckpointStore checkpoints;
    Checkpoint::Schedule        checkpoint_schedule;
    /** The memory estimate of the run and what the machine has (banner). */
    MemoryEstimate        memory_estimate;
    Core::AvailableMemory available_memory;
    /** The mesh-motion hook (setup_modules()). */
    boost::signals2::scoped_connection mesh_moved;
    /** The velocity of the last iterations of the coupling, the initial
     * guess of the next solve (null without). */
    std::unique_ptr<dealii::TrilinosWrappers::MPI::BlockVector> next_initial_guess;
    /** The velocity of the last solve and its change from the one before
     * (watch_velocity_reversals(); empty: none, e.g. after a mesh
     * change). */
    dealii::TrilinosWrappers::MPI::Vector last_velocity, last_velocity_change;
    Core::ReversalMonitor                 velocity_reversals;
    /** The postprocessors of the run (Postprocess::make_postprocessors). */
    std::vector<std::unique_ptr<Postprocess::Postprocessor<dim>>> postprocessors;
  };
} // namespace strata

#pragma once

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <map>
#include <strata/checkpoint/checkpoint_store.h>
#include <strata/core/steady_state.h>
#include <strata/core/time_stepper.h>
#include <strata/energy/temperature_solver.h>
#include <strata/mesh/box.h>
#include <strata/mesh/free_surface.h>
#include <strata/mesh/moving_box.h>
#include <strata/output/pvd_series.h>
#include <strata/output/statistics_table.h>
#include <strata/postprocess/tracers.h>
#include <strata/swarm/particle_set.h>
#include <strata/swarm/population_control.h>
#include <string>

namespace strata::Checkpoint
{
  /**
   * The state of a run that a checkpoint keeps, as pointers to the run's
   * own objects (null where the scene has none): the mesh and its moved
   * vertices, the Stokes solution, the particles, the temperature, the
   * time state of the stepper and the steady-state test, the particle
   * census, the statistics table, the PVD series, the tracers and the
   * resolved parameters (doc/restart.md).
   */
  template <int dim>
  struct RunState
  {
    dealii::parallel::distributed::Triangulation<dim> *triangulation = nullptr;
    const dealii::DoFHandler<dim>                     *stokes_dofs   = nullptr;
    /** The element's name (FE::to_string), checked on resume. */
    std::string                                 element;
    dealii::TrilinosWrappers::MPI::BlockVector *solution           = nullptr;
    dealii::TrilinosWrappers::MPI::BlockVector *ghosted_solution   = nullptr;
    Swarm::ParticleSet<dim>                    *swarm              = nullptr;
    Swarm::Census                              *census             = nullptr;
    Energy::TemperatureSolver<dim>             *temperature        = nullptr;
    Energy::TemperatureReport                  *temperature_report = nullptr;
    Core::TimeStepper                          *time_stepper       = nullptr;
    Core::SteadyState                          *steady_state       = nullptr;
    Mesh::MovingBox<dim>                       *box                = nullptr;
    Mesh::FreeSurface<dim>                     *free_surface       = nullptr;
    Output::StatisticsTable                    *statistics         = nullptr;
    Output::PvdSeries                          *pvd                = nullptr;
    Postprocess::Tracers<dim>                  *tracers            = nullptr;
    const dealii::ParameterHandler             *resolved           = nullptr;
  };

  /**
   * Write a checkpoint of @p state at the start of step @p step (time
   * @p time, reached by a step @p dt; @p wall_seconds of the run so far)
   * into a new slot of @p store (collective). Prints one line on @p out.
   */
  template <int dim>
  void
  write_checkpoint(CheckpointStore                  &store,
                   const RunState<dim>              &state,
                   unsigned int                      step,
                   double                            time,
                   double                            dt,
                   double                            wall_seconds,
                   MPI_Comm                          comm,
                   const dealii::ConditionalOStream &out);

  /**
   * Resuming a run from the newest valid checkpoint of a store, in the
   * order the run needs: the constructor picks and accepts the checkpoint
   * (same parameters, dimension and element, else an InputError) and
   * writes nothing; then restore_time_state(), restore_mesh() before the
   * run builds its DoFs and particles, and restore_fields() after.
   */
  template <int dim>
  class Resume
  {
  public:
    Resume(const CheckpointStore            &store,
           const dealii::ParameterHandler   &resolved,
           const std::string                &element,
           MPI_Comm                          comm,
           const dealii::ConditionalOStream &out);

    /** The step, time and step length of the checkpoint, and the wall
     * seconds of the run before it. */
    unsigned int step = 0;
    double       time = 0, dt = 0, wall_seconds = 0;

    /** The time state of the stepper and the steady-state test, and the
     * census. */
    void
    restore_time_state(const RunState<dim> &state) const;

    /** The mesh of the checkpoint: refinement, the box motion and, on the
     * same number of ranks, the saved vertices bit for bit. */
    void
    restore_mesh(const Mesh::BoxParameters &box, const RunState<dim> &state) const;

    /** The data attached to the cells (particles, Stokes solution,
     * temperature, a free surface's vertices), the statistics, the PVD series (rewritten when
     * @p write_pvd) and the tracers. */
    void
    restore_fields(const RunState<dim> &state, bool write_pvd) const;

    /** The number of ranks that wrote the checkpoint. */
    unsigned int
    ranks() const
    {
      return saved_ranks;
    }

    /** Whether the checkpoint keeps a free surface's vertex positions
     * with the cells (so that it resumes on any number of ranks; older
     * checkpoints keep them rank by rank only). */
    bool
    keeps_free_surface() const
    {
      return record.count("free_surface_positions") > 0;
    }

    /** One line for the log: what was resumed and how long it took. */
    std::string
    summary(double seconds) const;

  private:
    MPI_Comm                           comm;
    std::string                        slot;
    std::map<std::string, std::string> record;
    unsigned int                       saved_ranks = 0;

    double
    number(const std::string &key) const;
  };
} // namespace strata::Checkpoint

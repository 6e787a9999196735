#pragma once

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>
#include <memory>
#include <strata/core/steady_state.h>
#include <strata/core/time_stepper.h>
#include <strata/fe/field_at.h>
#include <strata/mesh/adaptivity.h>
#include <strata/mesh/free_surface.h>
#include <strata/mesh/moving_box.h>
#include <strata/output/field_writer.h>
#include <strata/output/pvd_series.h>
#include <strata/postprocess/nodal_velocity.h>
#include <strata/postprocess/postprocessor.h>
#include <strata/postprocess/tracers.h>
#include <strata/scenes/scene.h>
#include <strata/swarm/lagrangian_points.h>
#include <string>
#include <vector>

namespace strata::Postprocess
{
  /**
   * What the postprocessors of a run read besides the step: long-lived
   * objects of the run, each null when the scene lacks it.
   */
  template <int dim>
  struct Sources
  {
    MPI_Comm                          comm;
    const dealii::ConditionalOStream *out              = nullptr;
    const std::string                *output_directory = nullptr;
    const Scenes::Scene<dim>         *scene            = nullptr;
    const Core::TimeStepper          *time_stepper     = nullptr;
    Core::SteadyState                *steady_state     = nullptr;
    const Mesh::MovingBox<dim>       *box              = nullptr;
    const Mesh::FreeSurface<dim>     *free_surface     = nullptr;
    Swarm::LagrangianPoints<dim>     *lagrangian       = nullptr;
    Tracers<dim>                     *tracers          = nullptr;
    const ReferenceVelocity<dim>     *reference        = nullptr;
    /** Write nodal_velocity.csv at step 0. */
    bool nodal_velocity = false;
    /** The VTU output (null: no field output). */
    Output::FieldWriter<dim>         *fields      = nullptr;
    Output::PvdSeries                *pvd         = nullptr;
    const Stokes::CellMaterialFields *cell_fields = nullptr;
    /** The temperature field (null without one). */
    const dealii::DoFHandler<dim>               *temperature_dofs = nullptr;
    const dealii::TrilinosWrappers::MPI::Vector *temperature      = nullptr;
    /** The temperature at points of a cell (empty without one). */
    FE::FieldAt<dim> temperature_at;
    /** Whether the temperature is stabilised by entropy viscosity (its
     * largest value is a column). */
    bool entropy_viscosity = false;
    /** Whether flow and temperature are iterated within each step
     * (statistics.csv then has coupling_iterations and coupling_change). */
    bool coupled = false;
    /** Timing: the run's wall clock, the seconds before it (a resumed run)
     * and the set-up seconds. */
    const dealii::Timer *wall_clock    = nullptr;
    const double        *wall_offset   = nullptr;
    const double        *setup_seconds = nullptr;
    /** The adaptation at the start of the step and its seconds (null: the
     * mesh does not adapt). */
    const Mesh::AdaptationReport *adaptation    = nullptr;
    const double                 *adapt_seconds = nullptr;
  };

  /**
   * The postprocessors of a run, in the order of their columns in
   * statistics.csv: solver, flow, box motion, particles, materials, stress
   * history, heat flow, tracers, the reference error, the nodal velocity
   * file, benchmark errors, timing and memory, steady state; then the field
   * output and the progress line. Only those the scene needs are built.
   */
  template <int dim>
  std::vector<std::unique_ptr<Postprocessor<dim>>>
  make_postprocessors(const Sources<dim> &sources);

  // One factory per postprocessor (each in its own source file).
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_solver_columns(const Sources<dim> &sources);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_flow_columns();
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_adaptivity_columns(const Sources<dim> &sources);

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_box_columns(const Sources<dim> &sources);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_surface_columns(const Sources<dim> &sources);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_particle_columns(const Sources<dim> &sources);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_material_columns(const Sources<dim> &sources);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_stress_columns(const Sources<dim> &sources);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_heat_flow_columns(bool entropy_viscosity, bool coupled);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_tracer_rows(const Sources<dim> &sources);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_reference_error(const Sources<dim> &sources);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_nodal_velocity_file(const Sources<dim> &sources);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_benchmark_errors(const Sources<dim> &sources);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_timing_columns(const Sources<dim> &sources);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_steady_state_columns(const Sources<dim> &sources);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_field_output(const Sources<dim> &sources);
  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_progress_line(const Sources<dim> &sources);
} // namespace strata::Postprocess

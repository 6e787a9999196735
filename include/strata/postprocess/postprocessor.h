#pragma once

#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <strata/energy/temperature_solver.h>
#include <strata/fe/stokes_dofs.h>
#include <strata/output/statistics_table.h>
#include <strata/postprocess/solution_norms.h>
#include <strata/stokes/nonlinear_solver.h>
#include <strata/swarm/population_control.h>

namespace strata::Postprocess
{
  /** What the postprocessors read after the solve of a step. */
  template <int dim>
  struct StepState
  {
    unsigned int step = 0;
    double       time = 0;
    /** The step that led to @p time (0 for the first). */
    double                      dt      = 0;
    const FE::StokesDofs<dim>  *dofs    = nullptr;
    const dealii::Mapping<dim> *mapping = nullptr;
    /** The ghosted Stokes solution of the step. */
    const dealii::TrilinosWrappers::MPI::BlockVector *solution = nullptr;
    const Stokes::NonlinearReport                    *report   = nullptr;
    const VelocityStatistics                         *velocity = nullptr;
    /** With particles: their census after the last move. */
    const Swarm::Census *census = nullptr;
    /** With a temperature field: its heat flow and last solve. */
    const Energy::HeatFlow          *heat_flow   = nullptr;
    const Energy::TemperatureReport *temperature = nullptr;
    /** Whether the fields of this step are written (an output step, the
     * last step, or a step whose solve failed). */
    bool write_fields = false;
  };

  /**
   * One postprocessor: after the solve of every step it adds its columns to
   * the statistics row and writes its own files (tracers.csv, the VTU
   * fields, ...). The postprocessors of a run are built, in the order of
   * their columns, by make_postprocessors() (postprocessors.h), from what
   * the scene has: there is no registration by macros, the list is the
   * registry.
   */
  template <int dim>
  class Postprocessor
  {
  public:
    virtual ~Postprocessor() = default;

    virtual void
    execute(const StepState<dim> &state, Output::StatisticsTable &row) = 0;
  };
} // namespace strata::Postprocess

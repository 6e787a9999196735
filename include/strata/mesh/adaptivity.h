#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/lac/vector.h>
#include <functional>
#include <strata/core/prm_reader.h>
#include <string>
#include <vector>

namespace strata::Mesh
{
  /** What an adaptation of the mesh looks at (doc/adaptivity.md). */
  enum class RefinementCriterion
  {
    /** Cells whose particles (or, without particles, whose vertices and
     * centre in the initial layout) carry more than one material, and their
     * face neighbours. */
    material_interface,
    /** log10(largest / smallest viscosity) over the cell's integration
     * points at the last solve (a jump inside the cell). */
    viscosity,
    /** h |edot|: the cell's diameter times the second invariant of the
     * strain rate at its centre (shear bands). */
    strain_rate,
    /** Kelly's estimator on the velocity: the jumps of its normal
     * derivative across the cell's faces (an error indicator). */
    velocity,
    /** Kelly's estimator on the temperature. */
    temperature
  };

  std::string
  to_string(RefinementCriterion criterion);

  /**
   * Subsection "Adaptivity": refinement and coarsening of the mesh during
   * the run, every `Interval` steps and `Initial adaptation steps` times
   * before the first solve.
   */
  struct AdaptivityParameters
  {
    unsigned int                     interval         = 0;
    unsigned int                     initial_steps    = 0;
    unsigned int                     min_level        = 0;
    unsigned int                     max_level        = 0;
    double                           refine_fraction  = 0.3;
    double                           coarsen_fraction = 0.5;
    unsigned long long               max_cells        = 0;
    std::vector<RefinementCriterion> criteria;
    /** One per criterion. */
    std::vector<double> weights;

    bool
    enabled() const
    {
      return interval > 0 || initial_steps > 0;
    }

    bool
    uses(RefinementCriterion criterion) const;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Parse and check against the initial mesh's @p global_refinement. */
    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const Core::PrmReader    &reader,
                     unsigned int              global_refinement);
  };

  /** What one adaptation did (global counts). */
  struct AdaptationReport
  {
    unsigned long long cells_after = 0;
    /** Cells flagged for refinement and for coarsening after the limits. */
    unsigned long long refined   = 0;
    unsigned long long coarsened = 0;
  };

  /**
   * Flag the locally owned cells of @p triangulation: the `Refine fraction`
   * of the cells with the largest @p indicator for refinement (fewer where
   * the mesh would exceed `Maximum number of cells`; never a cell whose
   * indicator is 0) and the `Coarsen fraction` with the smallest for
   * coarsening, cells of equal indicator together (doc/adaptivity.md,
   * "Marking"); then no cell above `Maximum refinement level` or coarsened
   * below `Minimum refinement level` or below @p floor_level (the
   * refinement regions' level of the cell), and a cell below its floor
   * level is refined. Then prepare_coarsening_and_refinement(): the flags
   * are final.
   */
  template <int dim>
  AdaptationReport
  mark_cells(dealii::parallel::distributed::Triangulation<dim>                     &triangulation,
             const dealii::Vector<float>                                           &indicator,
             const AdaptivityParameters                                            &parameters,
             const std::function<unsigned int(
               const typename dealii::Triangulation<dim>::active_cell_iterator &)> &floor_level);
} // namespace strata::Mesh

#pragma once

#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <memory>
#include <strata/core/prm_reader.h>
#include <strata/fe/field_at.h>
#include <strata/mesh/box.h>
#include <strata/output/statistics_table.h>
#include <strata/postprocess/postprocess_parameters.h>
#include <strata/swarm/particle_set.h>
#include <string>
#include <vector>

namespace strata::Postprocess
{
  /**
   * A few named material points followed through the run (the sample
   * points a, b, c of the paper's extension experiment): moved with the
   * finite element velocity by the midpoint rule, like the particles, and
   * written to tracers.csv every step with their position, displacement,
   * velocity and the history of the nearest particle of their cell (stress and its
   * second invariant, plastic strain, yield flag).
   *
   * Every rank looks for each tracer among its own cells; the lowest rank
   * that owns a cell containing it evaluates, and the values are summed
   * over the ranks, so that each tracer counts once. A tracer that leaves
   * the mesh (through an open face) is reported once and then written as
   * empty cells.
   */
  template <int dim>
  class Tracers
  {
  public:
    Tracers(std::vector<std::string>        names,
            std::vector<dealii::Point<dim>> points,
            const std::string              &filename,
            MPI_Comm                        comm);

    /** Move the tracers by @p dt with the velocity of @p solution (ghosted),
     * on the mesh as it is before it moves. */
    void
    advance(const dealii::DoFHandler<dim>                    &dof_handler,
            const dealii::Mapping<dim>                       &mapping,
            const dealii::TrilinosWrappers::MPI::BlockVector &solution,
            double                                            dt);

    /** Write one row of tracers.csv, with the velocity of @p solution
     * (ghosted) at the tracers, the stress and plastic strain of the
     * nearest particle of @p swarm (may be null) and the @p temperature
     * (may be empty) at the tracers. */
    void
    write(unsigned int                                      step,
          double                                            time,
          const dealii::DoFHandler<dim>                    &dof_handler,
          const dealii::Mapping<dim>                       &mapping,
          const dealii::TrilinosWrappers::MPI::BlockVector &solution,
          const Swarm::ParticleSet<dim>                    *swarm,
          const FE::FieldAt<dim>                           &temperature);

    /** Positions, lost flags and the rows so far (for a checkpoint). */
    std::string
    save() const;

    /** Restore save() and rewrite tracers.csv (collective). */
    void
    load(const std::string &text);

  private:
    using cell_iterator = typename dealii::DoFHandler<dim>::active_cell_iterator;

    /** For each point, the locally owned cell that holds it, if this rank is
     * the lowest to own one (else an invalid iterator). */
    std::vector<cell_iterator>
    locate(const dealii::DoFHandler<dim>         &dof_handler,
           const dealii::Mapping<dim>            &mapping,
           const std::vector<dealii::Point<dim>> &x) const;

    /** The velocity at @p x in the @p cells that locate() found for them
     * (zero for lost tracers), the same on all ranks. */
    std::vector<dealii::Tensor<1, dim>>
    velocity(const dealii::DoFHandler<dim>                    &dof_handler,
             const dealii::Mapping<dim>                       &mapping,
             const std::vector<cell_iterator>                 &cells,
             const dealii::TrilinosWrappers::MPI::BlockVector &solution,
             const std::vector<dealii::Point<dim>>            &x);

    std::vector<std::string>        names;
    std::vector<dealii::Point<dim>> initial, position;
    std::vector<bool>               lost;
    MPI_Comm                        comm;
    Output::StatisticsTable         table;
  };

  /**
   * The tracers that @p parameters name (null when there are none), written
   * to @p filename; a point outside the box of @p box is an InputError
   * naming 'Postprocess/Tracer points'.
   */
  template <int dim>
  std::unique_ptr<Tracers<dim>>
  make_tracers(const PostprocessParameters &parameters,
               const Mesh::BoxParameters   &box,
               const std::string           &filename,
               const Core::PrmReader       &reader,
               MPI_Comm                     comm);
} // namespace strata::Postprocess

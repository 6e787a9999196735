#pragma once

#include <array>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <map>
#include <strata/core/prm_reader.h>
#include <strata/fe/stokes_dofs.h>
#include <string>

namespace strata::Postprocess
{
  /** Write the velocity at the support points of the velocity DoFs (rank 0
   * writes; columns x, y, (z,) u, v, (w)). @p solution must be ghosted. */
  template <int dim>
  void
  write_nodal_velocity(const FE::StokesDofs<dim>                        &dofs,
                       const dealii::Mapping<dim>                       &mapping,
                       const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                       const std::string                                &filename);

  /**
   * A nodal velocity from another run (e.g. a finer mesh that contains
   * every node of this one), and the error measure of Moresi et al. (2003,
   * eq. 16): Err = sqrt( sum_n |V_n - v_n|^2 / sum_n |V_n|^2 ) over the
   * velocity nodes n of the current mesh.
   */
  template <int dim>
  class ReferenceVelocity
  {
  public:
    /** Read @p filename; an InputError names @p path if it cannot be read. */
    ReferenceVelocity(const std::string     &filename,
                      const Core::PrmReader &reader,
                      const std::string     &path);

    /** Err of @p solution (ghosted); a RunError if a node is missing. */
    double
    error(const FE::StokesDofs<dim>                        &dofs,
          const dealii::Mapping<dim>                       &mapping,
          const dealii::TrilinosWrappers::MPI::BlockVector &solution) const;

  private:
    std::map<std::array<long long, dim>, std::array<double, dim>> velocity;
    std::string                                                   filename;
  };
} // namespace strata::Postprocess

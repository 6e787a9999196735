#pragma once

#include <cstdint>
#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <memory>
#include <strata/fe/stokes_element.h>
#include <strata/fe/velocity_boundary.h>
#include <vector>

namespace strata::FE
{
  /**
   * Degrees of freedom of the Stokes problem: the element, the DoFHandler
   * numbered in two blocks (velocity, pressure), the owned and relevant index
   * sets of each block, and the constraints (hanging nodes and velocity
   * boundary conditions).
   */
  template <int dim>
  class StokesDofs
  {
  public:
    StokesDofs(const dealii::Triangulation<dim> &triangulation, StokesElement element);

    /** Distribute and renumber the DoFs; call after every mesh change. */
    void
    distribute();

    /** Rebuild the constraints for the boundary conditions at @p time. */
    void
    make_constraints(const VelocityBoundary<dim> &boundary,
                     const dealii::Mapping<dim>  &mapping,
                     double                       time);

    StokesElement
    element() const
    {
      return element_type;
    }

    const dealii::FESystem<dim> &
    fe() const
    {
      return *fe_system;
    }

    const dealii::DoFHandler<dim> &
    dof_handler() const
    {
      return handler;
    }

    /** Locally owned DoFs of the velocity (0) and pressure (1) blocks. */
    const std::vector<dealii::IndexSet> &
    owned_partitioning() const
    {
      return owned;
    }

    /** Locally relevant DoFs of each block. */
    const std::vector<dealii::IndexSet> &
    relevant_partitioning() const
    {
      return relevant;
    }

    const dealii::IndexSet &
    locally_relevant_dofs() const
    {
      return all_relevant;
    }

    const dealii::AffineConstraints<double> &
    constraints() const
    {
      return constraint_set;
    }

    /**
     * A fingerprint (Core::Fingerprint) of which DoFs are constrained to
     * which others with which weights, without the inhomogeneities: the
     * part of the constraints that enters a matrix. Set by
     * make_constraints().
     */
    std::uint64_t
    constraint_structure() const
    {
      return structure;
    }

    /** Number of velocity and pressure DoFs (global). */
    dealii::types::global_dof_index
    n_velocity_dofs() const
    {
      return dofs_per_block[0];
    }

    dealii::types::global_dof_index
    n_pressure_dofs() const
    {
      return dofs_per_block[1];
    }

  private:
    StokesElement                                element_type;
    std::unique_ptr<dealii::FESystem<dim>>       fe_system;
    dealii::DoFHandler<dim>                      handler;
    std::vector<dealii::IndexSet>                owned, relevant;
    dealii::IndexSet                             all_relevant;
    std::vector<dealii::types::global_dof_index> dofs_per_block;
    dealii::AffineConstraints<double>            constraint_set;
    std::uint64_t                                structure = 0;
  };
} // namespace strata::FE

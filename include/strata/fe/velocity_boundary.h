#pragma once

#include <deal.II/base/function.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>

#include <memory>
#include <string>
#include <vector>

namespace strata::FE
{
  /** Velocity boundary condition on one face of the box. */
  enum class BoundaryKind
  {
    /** Zero normal velocity, zero tangential traction. */
    free_slip,
    /** Zero velocity. */
    no_slip,
    /** Every velocity component prescribed by a function of x and t. */
    velocity,
    /** Outward normal velocity prescribed (positive: flow out of the box),
     * zero tangential traction. */
    normal_velocity,
    /** Zero traction: (2 eta D - p I) n = 0. */
    open
  };

  /** The prm spelling of a boundary kind. */
  std::string
  to_string(BoundaryKind kind);

  /**
   * Velocity boundary conditions of the box, indexed by boundary id (see
   * Mesh::BoxParameters for the face numbering).
   *
   * Where two faces share degrees of freedom (edges, corners), a velocity
   * component constrained by one face keeps the value of the face applied
   * first, in the order: velocity, normal velocity, no slip, free slip.
   */
  template <int dim>
  struct VelocityBoundary
  {
    VelocityBoundary();

    std::vector<BoundaryKind> kind;
    /** For `velocity`: dim components; for `normal velocity`: one. */
    std::vector<std::shared_ptr<dealii::Function<dim>>> function;

    /** Whether some face has zero traction (the pressure is then unique). */
    bool
    has_open_boundary() const;

    /**
     * Add the Dirichlet constraints at @p time to @p constraints (velocity
     * components of a Stokes FESystem with pressure as component dim).
     */
    void
    add_constraints(const dealii::DoFHandler<dim>     &dof_handler,
                    const dealii::Mapping<dim>        &mapping,
                    double                             time,
                    dealii::AffineConstraints<double> &constraints) const;
  };
} // namespace strata::FE

#pragma once

#include <deal.II/base/function.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <map>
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
    open,
    /** Zero traction, and the face moves with the flow (Mesh::FreeSurface). */
    free_surface
  };

  /**
   * The support points of the velocity DoFs of the locally owned and ghost
   * cells (the FESystem as a whole has none, because of its discontinuous
   * pressure).
   */
  template <int dim>
  std::map<dealii::types::global_dof_index, dealii::Point<dim>>
  velocity_support_points(const dealii::DoFHandler<dim> &dof_handler,
                          const dealii::Mapping<dim>    &mapping);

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
    /**
     * For `velocity`, optionally: where this function is nonzero the
     * velocity is prescribed; elsewhere on the face the condition is free
     * slip (e.g. a lid driven over part of the top only). nullptr: the whole
     * face.
     */
    std::vector<std::shared_ptr<dealii::Function<dim>>> region;

    /** Whether some face has zero traction, open or free surface (the
     * pressure is then unique). */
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

  private:
    /** `velocity` inside region[id], free slip elsewhere on face @p id. */
    void
    add_region_constraints(const dealii::DoFHandler<dim>     &dof_handler,
                           const dealii::Mapping<dim>        &mapping,
                           double                             time,
                           unsigned int                       id,
                           const dealii::Function<dim>       &velocity,
                           dealii::AffineConstraints<double> &constraints) const;
  };
} // namespace strata::FE

#pragma once

#include <strata/energy/temperature_field.h>
#include <strata/fe/integration_points.h>
#include <strata/fe/stokes_dofs.h>
#include <strata/fe/pressure_shapes.h>
#include <strata/fe/velocity_shapes.h>
#include <strata/rheology/averaging.h>
#include <strata/rheology/material_model.h>
#include <strata/stokes/stokes_system.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/vector.h>

#include <memory>

namespace strata::Stokes
{
  /** Everything the assembly of one Stokes system depends on. */
  template <int dim>
  struct AssemblyInputs
  {
    const FE::IntegrationPointSource<dim> *points   = nullptr;
    const Rheology::MaterialModel<dim>    *material = nullptr;
    dealii::Tensor<1, dim>                 gravity;
    Rheology::Averaging                    averaging = Rheology::Averaging::none;
    double                                 time      = 0;
    /** Ghosted current solution, for laws that depend on the strain rate,
     * spin or pressure. */
    const dealii::TrilinosWrappers::MPI::BlockVector *current_solution = nullptr;
    /** The elastic time step dte for viscoelastic laws. */
    double elastic_time_step = 0;
    /** The temperature at the points (empty: no temperature field) and its
     * buoyancy. */
    Energy::TemperatureAt<dim> temperature;
    Energy::ThermalBuoyancy    buoyancy;
  };

  /** Per-cell material summaries for output (indexed by active cell). */
  struct CellMaterialFields
  {
    dealii::Vector<float> viscosity; // weighted harmonic mean
    dealii::Vector<float> density;   // weighted arithmetic mean
    dealii::Vector<float> material;  // material of the largest weight
  };

  /**
   * Assembles the Stokes system cell by cell:
   * - the viscous block  A_ij = sum_q w_q 2 eta_q eps(phi_i) : eps(phi_j) and
   *   the body force     f_i  = sum_q w_q ((rho_q g + f_q) . phi_i
   *                                        - S_q : eps(phi_i))
   *   at the cell's integration points (Gauss points or particles), S being
   *   the known stress of viscoelastic laws;
   * - for compressible materials the pressure block -int psi_i psi_j / zeta;
   * - the divergence block B_ij = -int psi_i div phi_j and the Schur
   *   complement approximation int psi_i psi_j / eta_K on Gauss points, since
   *   they are purely geometric (eta_K: the weighted harmonic mean of the
   *   cell's point viscosities).
   */
  template <int dim>
  class StokesAssembler
  {
  public:
    StokesAssembler(const FE::StokesDofs<dim> &dofs,
                    const dealii::Mapping<dim> &mapping);

    /**
     * Assemble into @p system (matrix, rhs and Schur inverse), with the
     * pressure scaling already set in @p system. Throws a Core::RunError on
     * every rank if some cell has no integration points.
     */
    void
    assemble(const AssemblyInputs<dim> &inputs,
             StokesSystem<dim>         &system,
             CellMaterialFields        *fields = nullptr);

    /**
     * The mesh has moved. FEValues reuses the geometry of the previous
     * cell when the new one is a translation of it (deal.II's cell
     * similarity), which is wrong after the vertices moved: rebuild it.
     */
    void
    geometry_changed();

  private:
    const FE::StokesDofs<dim>  &dofs;
    const dealii::Mapping<dim> &mapping;
    const dealii::QGauss<dim>              gauss;
    std::unique_ptr<dealii::FEValues<dim>> gauss_values_storage;
    /** Velocity and pressure shape functions at the integration points. */
    FE::VelocityShapes<dim>     shapes;
    FE::PressureShapes<dim>     pressure_shapes;
  };
} // namespace strata::Stokes

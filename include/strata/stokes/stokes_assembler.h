#pragma once

#include <cstdint>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/vector.h>
#include <functional>
#include <memory>
#include <strata/fe/field_at.h>
#include <strata/fe/integration_points.h>
#include <strata/fe/pressure_shapes.h>
#include <strata/fe/stokes_dofs.h>
#include <strata/fe/velocity_shapes.h>
#include <strata/rheology/averaging.h>
#include <strata/rheology/material_model.h>
#include <strata/stokes/coefficient_split.h>
#include <strata/stokes/stokes_system.h>

namespace strata::Stokes
{
  /** Boussinesq buoyancy: body force -rho_ref alpha (T - T_ref) g. */
  struct ThermalBuoyancy
  {
    double expansion             = 0;
    double reference_density     = 1;
    double reference_temperature = 0;
  };

  /**
   * The free-surface stabilisation of Kaus, Muehlhaus & May (2010): the
   * surface load of the surface at t + theta dt, to first order in the
   * surface motion: -theta dt int_F rho_K (g.n)(u.n)(v.n) added to the
   * viscous block on the free faces F, rho_K the cell's mean density (the
   * density jump to the void above); doc/free-surface.md.
   */
  struct SurfaceStabilisation
  {
    /** By boundary id, the free faces (empty: none). */
    std::vector<bool> faces;
    /** theta times the step the surface is about to take. */
    double theta_dt = 0;

    bool
    active() const
    {
      return theta_dt > 0;
    }
  };

  /** A pressure on free faces (the traction -p n), at the time of the
   * solve: a surface load. */
  template <int dim>
  struct SurfaceLoad
  {
    /** By boundary id, the faces it acts on. */
    std::vector<bool> faces;
    /** The pressure (Pa, positive pushing into the domain) at a point;
     * empty: no load. */
    std::function<double(const dealii::Point<dim> &)> pressure;

    bool
    active() const
    {
      return static_cast<bool>(pressure);
    }
  };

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
    FE::FieldAt<dim> temperature;
    ThermalBuoyancy  buoyancy;
    /** Assemble Newton's system at current_solution u instead of Picard's:
     * the matrix K(u) + N(u), N the derivative of the viscosity along the
     * strain rate (stabilised to stay positive definite), and the
     * right-hand side F + N(u) u, whose solution is the Newton iterate
     * (doc/method.md section 9). Needs Averaging::none. */
    bool newton = false;
    /** With newton: add the pressure's part of the tangent at
     * Drucker-Prager points (MaterialOutputs::viscosity_pressure_derivative)
     * to the velocity-pressure block. */
    bool newton_pressure_derivative = false;
    /** The free-surface stabilisation (none by default). */
    SurfaceStabilisation surface;
    /** A load on the free surface (none by default). */
    SurfaceLoad<dim> load;
  };

  /** Per-cell material summaries for output (indexed by active cell). */
  struct CellMaterialFields
  {
    dealii::Vector<float> viscosity; // weighted harmonic mean
    dealii::Vector<float> density;   // weighted arithmetic mean
    dealii::Vector<float> material;  // material of the largest weight
    /** log10(largest / smallest viscosity) over the cell's integration
     * points, before any averaging (the adaptivity's viscosity criterion). */
    dealii::Vector<float> viscosity_contrast;

    /** Zeroed, for @p n_cells active cells. */
    void
    reinit(const unsigned int n_cells)
    {
      viscosity.reinit(n_cells);
      density.reinit(n_cells);
      material.reinit(n_cells);
      viscosity_contrast.reinit(n_cells);
    }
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
   *
   * With @p reuse_matrix, each cell's matrix inputs (points, weights,
   * viscosities, compressibility) are fingerprinted; when on every rank
   * every cell's are those of the last full assembly, and the mesh, the
   * constraints' structure, the pressure scaling and the augmentation are
   * too, only the right-hand side is assembled and the matrix (with its
   * matrix_version, so the solver keeps its AMG) stays (doc/method.md,
   * section 9, 'Keeping the matrix').
   */
  template <int dim>
  class StokesAssembler
  {
  public:
    StokesAssembler(const FE::StokesDofs<dim>  &dofs,
                    const dealii::Mapping<dim> &mapping,
                    bool                        reuse_matrix = true);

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

    /** Whether the last assemble() kept the matrix and assembled the
     * right-hand side only. */
    bool
    matrix_kept() const
    {
      return kept;
    }

  private:
    /** The local system of one cell and what it is built from. */
    struct CellData
    {
      CellData(unsigned int n_dofs, unsigned int n_pressure_dofs);

      FE::CellIntegrationPoints<dim> points;
      Rheology::MaterialInputs<dim>  material_in;
      Rheology::MaterialOutputs<dim> material_out;
      /** The harmonic mean of the points' viscosities (Schur complement). */
      double eta_cell = 0;
      /** log10(max / min) of the points' viscosity before averaging. */
      double viscosity_contrast = 0;
      /** 1 / bulk viscosity of the cell, 0 where incompressible. */
      double                     inverse_bulk = 0;
      dealii::FullMatrix<double> matrix;
      dealii::Vector<double>     rhs;
      /** The prescribed velocities of the cell's DoFs (0 elsewhere) and
       * A times them (the right-hand side of a kept matrix). */
      dealii::Vector<double> prescribed, correction;
      /** The scaled 1/eta pressure mass matrix (or, replacing it, the
       * cell's Schur complement), and the compressibility. */
      dealii::FullMatrix<double> mass, compressibility;
      /** cell_schur_complement's work space: the factor of the velocity
       * block and a column of it times B_K^T. */
      std::vector<double>                          schur_factor, schur_column;
      std::vector<dealii::types::global_dof_index> dof_indices, pressure_indices;
      std::vector<double>                          solution_values;
      /** Newton's work space: G : eps(phi_a) and H : eps(phi_a) of the
       * velocity shape functions at a point (newton_block). */
      std::vector<double> newton_trial, newton_test;
      /** The split of the coefficients between Gauss points and particles
       * (Particles/Coefficient reconstruction; CoefficientSplit), whether
       * it is set up for this cell, and the Gauss points' positions and
       * weights. */
      CoefficientSplit<dim>           split;
      bool                            split_ready = false;
      std::vector<dealii::Point<dim>> gauss_positions;
      std::vector<double>             gauss_weights;
      /** The viscous block's coefficient (2 eta w, halved) at the points
       * and, where split, at the Gauss points (empty otherwise). */
      std::vector<double> point_coefficient, gauss_coefficient;
      /** The body force and the stress memory per point (dim + the
       * independent stress components), and their fit at the Gauss
       * points. */
      std::vector<double> point_field, gauss_field;
    };

    /** The surface load's part of the cell's right-hand side,
     * -int_F p (v.n) on its loaded faces F. */
    void
    surface_load(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
                 const AssemblyInputs<dim>                                    &in,
                 CellData                                                     &data) const;

    /** The material law at the cell's points, averaged if asked. */
    void
    evaluate_material(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
                      const AssemblyInputs<dim>                                    &in,
                      CellData                                                     &data);

    /** Matrix and right-hand side, every cell; records the fingerprints. */
    void
    assemble_all(const AssemblyInputs<dim> &in,
                 StokesSystem<dim>         &system,
                 CellMaterialFields        *fields);

    /** The right-hand side only, while every cell's fingerprint is the
     * recorded one; false (the right-hand side incomplete) at the first
     * cell whose is not. */
    bool
    assemble_rhs_only(const AssemblyInputs<dim> &in,
                      StokesSystem<dim>         &system,
                      CellMaterialFields        *fields);

    /** The cell's DoFs, points, shape functions and material; false
     * (nothing else done) if the cell has no integration points. */
    bool
    prepare_cell(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
                 const AssemblyInputs<dim>                                    &in,
                 CellData                                                     &data);

    /** The cell's matrix from its points and material (viscous block,
     * geometric blocks, augmentation, compressibility). */
    void
    local_matrix(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
                 const StokesSystem<dim>                                      &system,
                 CellData                                                     &data);

    /** What the cell's matrix is built from, as a Core::Fingerprint. */
    std::uint64_t
    matrix_inputs(const CellData &data) const;

    /** What the whole matrix is built from besides the cells' inputs. */
    std::uint64_t
    global_inputs(const StokesSystem<dim> &system) const;

    /** The viscous block at the integration points (and the Gauss
     * points, where the coefficients are split). */
    void
    viscous_block(CellData &data) const;

    /** The viscous coefficients of the cell (CellData::point_coefficient,
     * gauss_coefficient), split where the points ask for it. */
    void
    viscous_coefficients(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
                         CellData                                                     &data);

    /** The lower triangle of sum_q c_q eps(phi_i) : eps(phi_j) (times 2,
     * halved in c) at the points of @p at, added to @p matrix. */
    void
    add_viscous(const FE::VelocityShapes<dim> &at,
                const std::vector<double>     &coefficient,
                dealii::FullMatrix<double>    &matrix) const;

    /** sum_q w_q (f_q . phi_i - S_q : eps(phi_i)) at the points of @p at,
     * with f and S packed in @p field as in CellData::point_field, added
     * to @p rhs. */
    void
    add_force(const FE::VelocityShapes<dim> &at,
              const std::vector<double>     &field,
              bool                           with_stress,
              const std::vector<double>     &weights,
              dealii::Vector<double>        &rhs) const;

    /** Newton's part N of the viscous block at the integration points
     * (and, with @p pressure_derivative, of the velocity-pressure block at
     * Drucker-Prager points), added to the matrix, and N x to the
     * right-hand side (x the current solution, at the points: G : eps(u)
     * and p); @p pressure_scaling is the system's s. */
    void
    newton_block(double pressure_scaling, bool pressure_derivative, CellData &data);

    /** The body force (and stress memory) at the integration points. */
    void
    body_force(const AssemblyInputs<dim> &in, CellData &data);

    /** The divergence block, the 1/eta pressure mass matrix and the
     * compressibility on Gauss points. */
    void
    geometric_blocks(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
                     double                                                        pressure_scaling,
                     CellData                                                     &data);

    /** The free-surface stabilisation on the cell's free faces, added to
     * the matrix. */
    void
    surface_stabilisation(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
                          const AssemblyInputs<dim>                                    &in,
                          CellData                                                     &data);

    /** A += gamma B_K^T W_K^{-1} B_K (incompressible cells). */
    void
    augment(double gamma, CellData &data) const;

    /** Replace the Schur approximation of the cell by its own Schur
     * complement B_K A_K^+ B_K^T (plus the compressibility), A_K the
     * cell's viscous block as assembled so far (with the augmentation),
     * B_K its divergence block (doc/method.md section 9); false (and
     * the 1/eta mass matrix kept) if A_K + delta I is not positive
     * definite. */
    bool
    cell_schur_complement(CellData &data) const;

    /** The pressure block -C of a compressible cell, added to the Schur
     * approximation as well. */
    void
    add_compressibility(CellData &data) const;

    /** Cell summaries for output. */
    void
    record_fields(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
                  const CellData                                               &data,
                  CellMaterialFields                                           &fields) const;

    const FE::StokesDofs<dim>             &dofs;
    const dealii::Mapping<dim>            &mapping;
    const dealii::QGauss<dim>              gauss;
    std::unique_ptr<dealii::FEValues<dim>> gauss_values_storage;
    /** Positions and weights of the Gauss points, for the coefficient
     * split (apart from gauss_values_storage, whose update flags and so
     * whose values stay those of the runs without a split). */
    std::unique_ptr<dealii::FEValues<dim>> gauss_geometry;
    /** Velocity on the free faces (surface_stabilisation). */
    std::unique_ptr<dealii::FEFaceValues<dim>> face_values;
    /** Velocity and pressure shape functions at the integration points. */
    FE::VelocityShapes<dim> shapes;
    /** Velocity shape functions at the Gauss points, where coefficients
     * are split. */
    FE::VelocityShapes<dim> gauss_shapes;
    FE::PressureShapes<dim> pressure_shapes;
    /** Local DoFs of the velocity and of the pressure. */
    std::vector<unsigned int> u_dofs, p_dofs;

    const bool reuse_matrix;
    /** Per active cell, matrix_inputs() of the last full assembly (empty:
     * none since the geometry changed), and its global_inputs(). */
    std::vector<std::uint64_t> cell_inputs;
    std::uint64_t              assembled_for = 0;
    bool                       kept          = false;
  };
} // namespace strata::Stokes

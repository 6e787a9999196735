#pragma once

#include <deal.II/base/function_parser.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <map>
#include <memory>
#include <strata/core/prm_reader.h>
#include <strata/energy/temperature_parameters.h>
#include <strata/fe/field_at.h>
#include <strata/mesh/mesh_velocity.h>
#include <utility>
#include <vector>

namespace strata::Energy
{
  struct TimeWeights;

  /** What one temperature step did. */
  struct TemperatureReport
  {
    unsigned int iterations = 0;
    double       seconds    = 0;
    /** The largest entropy viscosity of the step (0 without). */
    double max_artificial_viscosity = 0;
    /** With the iterated coupling of flow and temperature: the
     * temperature solves of the step and the last change of T between two
     * of them over the temperature range (iterations and seconds then sum
     * over the solves). */
    unsigned int coupling_iterations = 1;
    double       coupling_change     = 0;
  };

  /** Heat-flow diagnostics of the current temperature (all ranks). */
  struct HeatFlow
  {
    /** Outward heat flux -kappa grad T . n through each fixed-temperature
     * face (by boundary id), from the residual of the discrete heat
     * equation (consistent with the solution, unlike a point gradient). */
    std::map<unsigned int, double> face_flux;
    /** Nusselt number: outward flux at the top over kappa dT L / H with dT
     * the mean bottom minus mean top temperature; 0 unless both are fixed. */
    double nusselt          = 0;
    double mean_temperature = 0, min_temperature = 0, max_temperature = 0;
    /** 2D: -dT/dy at the corners top-left, top-right, bottom-right,
     * bottom-left (Blankenbach's q1..q4 when y is up). */
    std::vector<double> corner_gradients;
  };

  /**
   * The temperature field of a scene (doc/method.md section 7): continuous
   * FE_Q(k) on the Stokes mesh, advected with the Stokes velocity and
   * diffused, dT/dt + u . grad T = kappa laplace T + H, by variable-step
   * BDF2 (or the theta scheme) with SUPG or entropy-viscosity
   * stabilisation, solved by GMRES with algebraic multigrid.
   * Fixed temperatures on chosen faces, insulating elsewhere.
   */
  template <int dim>
  class TemperatureSolver
  {
  public:
    TemperatureSolver(const TemperatureParameters                             &parameters,
                      const dealii::parallel::distributed::Triangulation<dim> &triangulation,
                      const dealii::Mapping<dim>                              &mapping,
                      unsigned int                                             velocity_degree,
                      const Core::PrmReader                                   &reader);

    /** Distribute DoFs and build the matrix (after any mesh change). */
    void
    setup();

    /** Interpolate the initial temperature, or read it from the
     * 'Initial temperature file'; a NaN or Inf in it is a RunError naming
     * the parameters (it would otherwise show first as a NaN velocity). */
    void
    initialize();

    /** Write x, y, (z,) T at every node (rank 0 writes). */
    void
    write_nodal(const std::string &filename) const;

    /** A Core::RunError "@p which has a NaN or Inf value in the cell
     * centred at (...); @p advice" if the temperature has one. */
    void
    check_finite(const std::string &which, const std::string &advice) const;

    /**
     * Advance from @p time by @p dt with the velocity of @p stokes_solution
     * (ghosted, on @p stokes_dofs), at the start of the step: the solve of
     * step @p step + 1. A solver failure or a NaN in the result is a
     * Core::RunError naming that step (the previous step's output is kept).
     */
    TemperatureReport
    step(unsigned int                                      step,
         const dealii::DoFHandler<dim>                    &stokes_dofs,
         const dealii::TrilinosWrappers::MPI::BlockVector &stokes_solution,
         double                                            time,
         double                                            dt);

    /**
     * On a moving mesh: the velocity of the mesh over the steps that
     * follow (until set again), which step(), its entropy viscosity and
     * heat_flow() subtract from the flow's in the advection, so that the
     * nodal temperatures, which move with the mesh, follow the material
     * (doc/method.md section 7, "The temperature on a moving mesh"). Empty
     * (the default): the mesh stays.
     */
    void
    set_mesh_velocity(Mesh::VelocityAt<dim> velocity)
    {
      mesh_velocity = std::move(velocity);
    }

    /** Take back the last step(): the temperature, its history and the
     * step lengths are those before it (for a step that is repeated). */
    void
    undo_step();

    /** The largest difference between the current temperature and
     * @p earlier (ghosted or not, on this DoFHandler) over the range of the
     * current one (its largest magnitude if it is uniform; collective). */
    double
    change_since(const dealii::TrilinosWrappers::MPI::Vector &earlier) const;

    /** The temperature at unit-cell points of a cell, as the Stokes
     * assembly and the history update read it (values()). */
    FE::FieldAt<dim>
    field_at() const
    {
      return [this](const auto &cell, const auto &reference, auto &out)
      { values(cell, reference, out); };
    }

    /** Heat fluxes, Nusselt number, corner gradients, mean temperature, with
     * the velocity of @p stokes_solution (for the flux of the last step). */
    HeatFlow
    heat_flow(const dealii::DoFHandler<dim>                    &stokes_dofs,
              const dealii::TrilinosWrappers::MPI::BlockVector &stokes_solution) const;

    /** The temperature at unit-cell points of a cell of the mesh. */
    void
    values(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
           const std::vector<dealii::Point<dim>>                           &reference,
           std::vector<double>                                             &T) const;

    const dealii::DoFHandler<dim> &
    dof_handler() const
    {
      return dofs;
    }

    /** Ghosted current temperature. */
    const dealii::TrilinosWrappers::MPI::Vector &
    solution() const
    {
      return ghosted;
    }

    /** Around a repartition of the mesh: keep the three temperatures and
     * the artificial viscosity. */
    void
    prepare_for_repartition();
    void
    finish_repartition();

    /** Attach the three temperatures (T^{n+1}, T^n, T^{n-1}) and the
     * artificial viscosity to the mesh before the mesh is saved for a
     * checkpoint (after the Stokes vectors). */
    void
    prepare_for_serialization();

    /** After the mesh was loaded and setup(): read them back, with the last
     * time step @p dt and the one before, @p previous_dt (of BDF2 and of
     * the residuals). */
    void
    deserialize(double dt, double previous_dt);

    /** The last time step and the one before (for a checkpoint). */
    double
    last_time_step() const
    {
      return last_dt;
    }
    double
    previous_time_step() const
    {
      return previous_dt;
    }

    /** The largest artificial (entropy) viscosity of the last step, over
     * all ranks (0 without entropy viscosity). */
    double
    max_artificial_viscosity() const;

  private:
    /** Assemble and solve one step. */
    TemperatureReport
    solve_step(const dealii::DoFHandler<dim>                    &stokes_dofs,
               const dealii::TrilinosWrappers::MPI::BlockVector &stokes_solution,
               double                                            time,
               double                                            dt);

    /** The matrix and right-hand side of a step @p dt with @p weights. */
    void
    assemble(const dealii::DoFHandler<dim>                    &stokes_dofs,
             const dealii::TrilinosWrappers::MPI::BlockVector &stokes_solution,
             double                                            dt,
             const TimeWeights                                &weights);

    /** The entropy viscosity of each locally owned cell for the step
     * from T^n (old_ghosted) with the velocity of @p stokes_solution,
     * from the residual of T^n and T^{n-1}; the upper bound beta h |u|
     * without a T^{n-1} (@p dt_before, the step that joined them, 0).
     * doc/method.md section 7. */
    void
    compute_entropy_viscosity(const dealii::DoFHandler<dim>                    &stokes_dofs,
                              const dealii::TrilinosWrappers::MPI::BlockVector &stokes_solution,
                              double                                            dt_before);

    /** Dirichlet constraints at @p time. */
    void
    make_constraints(double time);

    const TemperatureParameters                             &parameters;
    const dealii::parallel::distributed::Triangulation<dim> &triangulation;
    const dealii::Mapping<dim>                              &mapping;
    MPI_Comm                                                 comm;
    const dealii::FE_Q<dim>                                  fe;
    dealii::DoFHandler<dim>                                  dofs;
    dealii::AffineConstraints<double>                        constraints;
    dealii::IndexSet                                         owned, relevant;
    dealii::TrilinosWrappers::SparseMatrix                   matrix;
    /** T^{n+1} (after a step: the current field), T^n and T^{n-1}. */
    dealii::TrilinosWrappers::MPI::Vector rhs, current, ghosted, old_ghosted, older_ghosted;
    /** Whether the temperature solve uses ILU(1) instead of AMG (from the
     * first step on which AMG stagnated on). */
    bool use_ilu = false;
    /** The velocity of the mesh (empty: the mesh stays). */
    Mesh::VelocityAt<dim> mesh_velocity;
    /** The last step and the one before it (0: none). */
    double last_dt = 0, previous_dt = 0;
    /** previous_dt before the last step (of undo_step()). */
    double dt_before_previous = 0;

    /** The artificial (entropy) viscosity of the last step, one value
     * per cell (FE_DGQ(0)), so that it goes with the cells through a
     * repartition and a checkpoint (the heat flux of the step reads it). */
    const dealii::FE_DGQ<dim>             cell_fe{0};
    dealii::DoFHandler<dim>               cell_dofs;
    dealii::TrilinosWrappers::MPI::Vector artificial_viscosity, artificial_viscosity_ghosted;
    std::unique_ptr<
      dealii::parallel::distributed::SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::Vector>>
      cell_transfer;

    /** The index of the artificial viscosity of @p cell (locally owned). */
    template <typename Cell>
    dealii::types::global_dof_index
    cell_index(const Cell &cell) const
    {
      const typename dealii::DoFHandler<dim>::active_cell_iterator c(&triangulation,
                                                                     cell->level(),
                                                                     cell->index(),
                                                                     &cell_dofs);
      return c->dof_index(0);
    }
    std::unique_ptr<dealii::FunctionParser<dim>>                         initial;
    const Core::PrmReader                                               &reader;
    std::map<unsigned int, std::unique_ptr<dealii::FunctionParser<dim>>> fixed;
    std::unique_ptr<
      dealii::parallel::distributed::SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::Vector>>
      transfer;
  };
} // namespace strata::Energy

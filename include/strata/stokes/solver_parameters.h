#pragma once

#include <deal.II/base/parameter_handler.h>
#include <strata/core/prm_reader.h>
#include <strata/fe/stokes_element.h>
#include <string>

namespace strata::Stokes
{
  /** Parameters of subsection "Stokes solver". */
  struct SolverParameters
  {
    enum class Method
    {
      /** FGMRES, right-preconditioned by the block-triangular
       * [A B^T; 0 -S]^{-1} with AMG on A and the cell-wise inverse of the
       * Schur approximation (schur_approximation) for S. */
      fgmres,
      /** The paper's scheme: CG on the pressure Schur complement
       * B A^{-1} B^T with an inner CG/AMG solve for every application. */
      uzawa
    };

    Method       method         = Method::fgmres;
    double       tolerance      = 1e-8;
    unsigned int max_iterations = 1000;
    /** How the preconditioner applies the inverse of the velocity block. */
    enum class VelocitySolve
    {
      /** One AMG V-cycle per outer iteration. */
      v_cycle,
      /** CG preconditioned by AMG to inner_tolerance. */
      cg,
      /** V-cycles first; if that solve does not converge, CG from the same
       * initial guess (resolved from 'automatic' for Q2-P1disc). */
      v_cycle_then_cg
    };

    VelocitySolve velocity_solve = VelocitySolve::v_cycle_then_cg;
    /** What a V-cycle of the velocity block is. */
    enum class VelocityPreconditioner
    {
      /** Trilinos ML's algebraic multigrid. */
      amg,
      /** Geometric multigrid on the mesh's levels (VelocityMultigrid). */
      geometric_multigrid
    };
    VelocityPreconditioner velocity_preconditioner = VelocityPreconditioner::geometric_multigrid;
    /** Degree of the geometric multigrid's Chebyshev smoother. */
    unsigned int multigrid_smoother_degree = 4;
    std::string  velocity_solve_text       = "automatic";
    /** Outer iterations of the V-cycle solve before CG takes over
     * (v_cycle_then_cg). */
    unsigned int max_v_cycle_iterations = 500;
    /** FGMRES search directions kept before a restart. */
    unsigned int restart_length      = 100;
    double       inner_tolerance     = 1e-2;
    bool         stop_on_failure     = true;
    unsigned int amg_smoother_sweeps = 2;
    double       amg_threshold       = 0.001;
    /** What the preconditioner inverts, cell by cell, for the Schur
     * complement B A^{-1} B^T (doc/method.md section 9). */
    enum class SchurApproximation
    {
      /** S_K = B_K A_K^+ B_K^T from the cell's own viscous block: sees how
       * the viscosity varies inside the cell. */
      cell_schur_complement,
      /** The pressure mass matrix weighted by 1 / eta_K, eta_K the harmonic
       * mean of the cell's integration-point viscosities. */
      weighted_mass
    };
    SchurApproximation schur_approximation = SchurApproximation::cell_schur_complement;
    double             augmentation        = 0;
    std::string        augmentation_text   = "automatic";
    /** Inner iterations (V-cycles or CG steps) allowed in one solve, summed
     * over all applications of the velocity block inverse. */
    unsigned int max_inner_iterations = 20000;
    /** A solve stops as stagnated when its residual has fallen by less than
     * stagnation_decrease over the last stagnation_window iterations
     * (0: never). */
    std::string  inner_budget_text   = "automatic";
    unsigned int stagnation_window   = 100;
    double       stagnation_decrease = 0.01;
    /** Keep the matrix and its AMG when their inputs did not change
     * (StokesAssembler). */
    bool reuse_matrix = true;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm, const Core::PrmReader &reader);

    /** Resolve the automatic choices for @p element. */
    void
    resolve(FE::StokesElement element, const Core::PrmReader &reader);
  };
} // namespace strata::Stokes

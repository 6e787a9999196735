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
       * viscosity-weighted pressure mass matrix for S. */
      fgmres,
      /** The paper's scheme: CG on the pressure Schur complement
       * B A^{-1} B^T with an inner CG/AMG solve for every application. */
      uzawa
    };

    Method       method         = Method::fgmres;
    double       tolerance      = 1e-8;
    unsigned int max_iterations = 1000;
    /** Inner velocity solves in the preconditioner: a single AMG V-cycle
     * (false) or CG preconditioned by AMG to inner_tolerance (true). */
    bool         inner_cg            = true;
    double       inner_tolerance     = 1e-2;
    bool         stop_on_failure     = true;
    unsigned int amg_smoother_sweeps = 2;
    double       amg_threshold       = 0.001;
    double       augmentation        = 0;
    std::string  augmentation_text   = "automatic";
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

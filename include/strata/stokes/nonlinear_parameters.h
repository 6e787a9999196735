#pragma once

#include <deal.II/base/parameter_handler.h>

namespace strata::Core
{
  class PrmReader;
}

namespace strata::Stokes
{
  /** Subsection "Nonlinear solver": Picard iterations on the effective
   * viscosity (plastic and power-law materials). Either test ends them; 0
   * turns a test off (not both). */
  struct NonlinearParameters
  {
    /** Stop when |R(u_k)| / |R(u_0)| is at most this (R: the residual of
     * the Stokes system assembled at u). */
    double residual_tolerance = 1e-6;
    /** Stop when |u_k - u_{k-1}| / |u_k| falls below this. */
    double       tolerance       = 1e-4;
    unsigned int max_iterations  = 30;
    bool         stop_on_failure = true;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Errors name the file and line of the parameter (@p reader). */
    void
    parse_parameters(dealii::ParameterHandler &prm, const Core::PrmReader &reader);
  };
} // namespace strata::Stokes

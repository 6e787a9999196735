#pragma once

#include <deal.II/base/parameter_handler.h>

namespace strata::Stokes
{
  /** Subsection "Nonlinear solver": Picard iterations on the effective
   * viscosity (plastic and power-law materials). */
  struct NonlinearParameters
  {
    /** Stop when |u_k - u_{k-1}| / |u_k| falls below this. */
    double       tolerance       = 1e-4;
    unsigned int max_iterations  = 30;
    bool         stop_on_failure = true;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);
  };
} // namespace strata::Stokes

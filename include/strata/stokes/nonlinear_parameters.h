#pragma once

#include <deal.II/base/parameter_handler.h>

namespace strata::Core
{
  class PrmReader;
}

namespace strata::Stokes
{
  /** How the nonlinear iterations linearise the law (doc/method.md
   * section 9). */
  enum class NonlinearScheme
  {
    /** Fixed point on the effective viscosity. */
    picard,
    /** Newton's tangent from the first iteration. */
    newton,
    /** Picard until the relative residual is below 'Newton switch
     * tolerance', then Newton. */
    picard_then_newton
  };

  /** Subsection "Nonlinear solver": iterations on the effective viscosity
   * of plastic, power-law and creep materials. Either test ends them; 0
   * turns a test off (not both). */
  struct NonlinearParameters
  {
    NonlinearScheme scheme = NonlinearScheme::picard;
    /** 'picard then newton' switches below this relative residual. */
    double newton_switch_tolerance = 1e-2;
    /** Most halvings of a Newton step in the backtracking line search
     * (0: full steps). */
    unsigned int max_line_search_steps = 5;
    /** Eisenstat-Walker forcing: the linear tolerance of a Newton solve
     * relative to the nonlinear residual it starts from. */
    bool eisenstat_walker = true;
    /** Newton's tangent includes d eta / d p of Drucker-Prager points. */
    bool pressure_derivative = false;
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

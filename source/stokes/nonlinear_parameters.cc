#include <strata/core/prm_reader.h>
#include <strata/stokes/nonlinear_parameters.h>

namespace strata::Stokes
{
  void
  NonlinearParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Nonlinear solver");
    prm.declare_entry("Residual tolerance",
                      "1e-6",
                      Double(0, 1),
                      "Picard iterations on the effective viscosity of plastic "
                      "and power-law materials stop when the nonlinear residual "
                      "of the Stokes equations (momentum and continuity, "
                      "assembled at the iterate itself) has fallen to this "
                      "fraction of its value at the step's initial guess, or "
                      "when the velocity change is below 'Tolerance', whichever "
                      "comes first (dimensionless; 0: this test is off).");
    prm.declare_entry("Tolerance",
                      "1e-4",
                      Double(0, 1),
                      "The second test of the Picard iterations: the relative "
                      "change of the velocity |u_k - u_{k-1}| / |u_k| falls "
                      "below this (dimensionless; 0: this test is off). It "
                      "ends the iterations where the residual cannot fall "
                      "further, at the accuracy of the linear solves.");
    prm.declare_entry("Maximum iterations",
                      "30",
                      Integer(1),
                      "Nonlinear iterations (linear solves) allowed per time step.");
    prm.declare_entry("Scheme",
                      "picard",
                      Selection("picard|newton|picard then newton"),
                      "How each iteration linearises the law: 'picard' solves "
                      "with the viscosity of the last iterate; 'newton' adds "
                      "the derivative of the viscosity along the strain rate "
                      "(power law, creep laws, yield; kept positive definite), "
                      "with a backtracking line search on the residual; "
                      "'picard then newton' starts with Picard and switches "
                      "when the relative residual is below 'Newton switch "
                      "tolerance' (doc/method.md section 9). Newton needs "
                      "'Materials/Viscosity averaging = none'.");
    prm.declare_entry("Newton switch tolerance",
                      "1e-2",
                      Double(0, 1),
                      "The relative residual below which 'picard then newton' "
                      "switches to Newton (dimensionless).");
    prm.declare_entry("Maximum line search steps",
                      "5",
                      Integer(0),
                      "Most halvings of a Newton step whose residual did not "
                      "fall (sufficient decrease: |R| <= (1 - 1e-4 lambda) "
                      "|R_previous|); 0: full steps.");
    prm.declare_entry("Eisenstat-Walker forcing",
                      "true",
                      Bool(),
                      "Solve each Newton step only as accurately as its "
                      "residual warrants: the linear tolerance relative to "
                      "the nonlinear residual is 0.9 (|R_k| / |R_k-1|)^2, "
                      "safeguarded, between 'Stokes solver/Relative "
                      "tolerance' and 0.1 (Eisenstat and Walker 1996, choice 2).");
    prm.declare_entry("Newton pressure derivative",
                      "false",
                      Bool(),
                      "Include the pressure's part of the tangent at yielding "
                      "Drucker-Prager points, 2 (d eta / d p) eps(u) in the "
                      "velocity-pressure block: the exact Newton matrix, no "
                      "longer a saddle point with B^T above B. Off by "
                      "default: on the notch benchmark its linear systems "
                      "defeat the block preconditioner (doc/nonlinear.md).");
    prm.declare_entry("On nonconvergence",
                      "stop",
                      Selection("stop|warn"),
                      "When the iterations do not reach the tolerance: stop "
                      "the run with a message (the step's output is written), "
                      "or warn, flag the step in statistics.csv and go on.");
    prm.leave_subsection();
  }

  void
  NonlinearParameters::parse_parameters(dealii::ParameterHandler &prm,
                                        const Core::PrmReader    &reader)
  {
    prm.enter_subsection("Nonlinear solver");
    residual_tolerance = prm.get_double("Residual tolerance");
    tolerance          = prm.get_double("Tolerance");
    if (residual_tolerance == 0 && tolerance == 0)
      Core::throw_input_error(reader,
                              "Nonlinear solver/Residual tolerance",
                              "is 0 and so is 'Nonlinear solver/Tolerance': give at least one "
                              "of the two tests a positive value, or the iterations could "
                              "stop only at 'Maximum iterations'");
    max_iterations                = prm.get_integer("Maximum iterations");
    const std::string scheme_name = prm.get("Scheme");
    scheme                        = scheme_name == "newton"             ? NonlinearScheme::newton :
                                    scheme_name == "picard then newton" ? NonlinearScheme::picard_then_newton :
                                                                          NonlinearScheme::picard;
    newton_switch_tolerance       = prm.get_double("Newton switch tolerance");
    max_line_search_steps         = prm.get_integer("Maximum line search steps");
    eisenstat_walker              = prm.get_bool("Eisenstat-Walker forcing");
    pressure_derivative           = prm.get_bool("Newton pressure derivative");
    stop_on_failure               = prm.get("On nonconvergence") == "stop";
    prm.leave_subsection();
  }
} // namespace strata::Stokes

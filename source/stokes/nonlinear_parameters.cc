#include <strata/stokes/nonlinear_parameters.h>

namespace strata::Stokes
{
  void
  NonlinearParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Nonlinear solver");
    prm.declare_entry("Tolerance",
                      "1e-4",
                      Double(0, 1),
                      "Picard iterations on the effective viscosity of plastic "
                      "and power-law materials stop when the relative change "
                      "of the velocity |u_k - u_{k-1}| / |u_k| falls below "
                      "this (dimensionless).");
    prm.declare_entry("Maximum iterations",
                      "30",
                      Integer(1),
                      "Picard iterations allowed per time step.");
    prm.declare_entry("On nonconvergence",
                      "stop",
                      Selection("stop|warn"),
                      "When the iterations do not reach the tolerance: stop "
                      "the run with a message (the step's output is written), "
                      "or warn, flag the step in statistics.csv and go on.");
    prm.leave_subsection();
  }

  void
  NonlinearParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Nonlinear solver");
    tolerance       = prm.get_double("Tolerance");
    max_iterations  = prm.get_integer("Maximum iterations");
    stop_on_failure = prm.get("On nonconvergence") == "stop";
    prm.leave_subsection();
  }
} // namespace strata::Stokes

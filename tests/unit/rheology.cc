// Pointwise rheology, without a mesh: the Maxwell update (both schemes),
// rotation by the spin, the Jaumann term, the yield return and the
// Drucker-Prager yield stress.

#include "check.h"

#include <cmath>
#include <strata/rheology/composite_materials.h>
#include <strata/rheology/plasticity.h>
#include <strata/rheology/viscoelasticity.h>

using namespace strata;
using namespace strata::Rheology;
using namespace strata::test;

namespace
{
  /** Largest relative error of the stress build-up tau_xx(t) under a
   * constant pure shear D = diag(e, -e) over t in (0, 5 alpha]. */
  double
  build_up_error(const StressUpdate scheme, const double dte)
  {
    const double                  eta = 1e22, mu = 1e10, e = 1e-14, alpha = eta / mu;
    dealii::SymmetricTensor<2, 2> D, tau;
    D[0][0] = e;
    D[1][1] = -e;
    const dealii::Tensor<2, 2> W;
    double                     worst = 0;
    for (double t = dte; t <= 5 * alpha * (1 + 1e-12); t += dte)
    {
      const double eta_eff = maxwell_effective_viscosity(eta, mu, dte, scheme);
      tau                  = 2. * eta_eff * D + maxwell_memory<2>(tau, W, eta, mu, dte, scheme);
      const double exact   = 2 * eta * e * (1 - std::exp(-t / alpha));
      worst                = std::max(worst, std::abs(tau[0][0] - exact) / exact);
    }
    return worst;
  }
} // namespace

int
main()
{
  const double eta = 1e22, mu = 1e10, alpha = eta / mu, dte = alpha / 10;
  check_relative("paper: eta_eff = eta dte / (dte + alpha)",
                 maxwell_effective_viscosity(eta, mu, dte, StressUpdate::paper),
                 eta * dte / (dte + alpha),
                 1e-14);
  check_relative("exponential: eta_eff = eta (1 - exp(-dte / alpha))",
                 maxwell_effective_viscosity(eta, mu, dte, StressUpdate::exponential),
                 eta * (1 - std::exp(-0.1)),
                 1e-14);

  dealii::SymmetricTensor<2, 2> tau;
  tau[0][0] = 3e6;
  tau[1][1] = -3e6;
  tau[0][1] = 1e6;
  const dealii::Tensor<2, 2> no_spin;
  check_relative("paper memory without spin: eta_eff / (mu dte) tau",
                 maxwell_memory<2>(tau, no_spin, eta, mu, dte, StressUpdate::paper)[0][1],
                 maxwell_effective_viscosity(eta, mu, dte, StressUpdate::paper) / (mu * dte) * 1e6,
                 1e-14);
  check_relative("exponential memory without spin: exp(-dte/alpha) tau",
                 maxwell_memory<2>(tau, no_spin, eta, mu, dte, StressUpdate::exponential)[0][1],
                 std::exp(-0.1) * 1e6,
                 1e-14);

  // Rotation by a spin W = [[0, -w], [w, 0]] (rigid rotation at rate w).
  dealii::Tensor<2, 2> W;
  const double         w = 0.3, t = 2.;
  W[0][1]      = -w;
  W[1][0]      = w;
  const auto R = rotation<2>(W, t);
  check_near("2D rotation: R_00 = cos(w t)", R[0][0], std::cos(w * t), 1e-15);
  check_near("2D rotation: R_10 = sin(w t)", R[1][0], std::sin(w * t), 1e-15);
  dealii::Tensor<2, 3> W3;
  W3[0][1]      = -0.2;
  W3[1][0]      = 0.2;
  W3[0][2]      = 0.5;
  W3[2][0]      = -0.5;
  W3[1][2]      = -0.1;
  W3[2][1]      = 0.1;
  const auto R3 = rotation<3>(W3, 1.7);
  const auto I3 = R3 * dealii::transpose(R3);
  check_near("3D rotation is orthogonal",
             (I3 - dealii::unit_symmetric_tensor<3>()).norm(),
             0,
             1e-14);
  check_near("3D rotation has det 1", dealii::determinant(R3), 1, 1e-14);
  // The axis w (W x = w cross x) stays fixed: w = (W_21, W_02, W_10).
  dealii::Tensor<1, 3> axis;
  axis[0] = W3[2][1];
  axis[1] = W3[0][2];
  axis[2] = W3[1][0];
  check_near("3D rotation keeps its axis", (R3 * axis - axis).norm(), 0, 1e-14);

  // Jaumann term for the 2D example: W tau - tau W.
  const auto J = jaumann_term<2>(tau, W);
  // (W tau)_00 = -w tau_10, (tau W)_00 = tau_01 w  =>  J_00 = -2 w tau_01.
  check_near("Jaumann term, xx", J[0][0], -2 * w * 1e6, 1e-9);
  check_near("Jaumann term, xy", J[0][1], w * (3e6 - (-3e6)), 1e-9);
  check_near("Jaumann term keeps the trace", dealii::trace(J), 0, 1e-9);

  // Yield return lands on the yield surface to round-off.
  dealii::SymmetricTensor<2, 2> D;
  D[0][0]              = 1e-13;
  D[1][1]              = -1e-13;
  D[0][1]              = 4e-14;
  const double eta_eff = 1e21, tau_y = 5e7;
  const auto   r      = yield_return<2>(eta_eff, D, tau, tau_y);
  const auto   stress = 2. * r.viscosity * D + r.memory;
  check_true("the prediction was beyond yield", r.yielding);
  check_relative("after the return |tau| = tau_y", second_invariant<2>(stress), tau_y, 1e-14);
  const auto below = yield_return<2>(eta_eff, D, tau, 1e12);
  check_true("below yield nothing changes", !below.yielding && below.viscosity == eta_eff);

  // Drucker-Prager against hand values.
  YieldParameters y;
  y.cohesion       = 1e7;
  y.friction_angle = 30. * M_PI / 180.;
  check_relative("Drucker-Prager: C cos 30 + p sin 30 at p = 100 MPa",
                 yield_stress(y, 1e8, 0, 0),
                 1e7 * std::sqrt(3.) / 2 + 5e7,
                 1e-14);
  check_relative("von Mises (phi = 0) ignores the pressure",
                 yield_stress(YieldParameters{2e7}, 3e8, 0, 0),
                 2e7,
                 1e-15);
  y.softened_cohesion = 2e6;
  y.softening_strain  = 0.5;
  check_relative("half-way softened cohesion at p = 0",
                 yield_stress(y, 0, 0.25, 0),
                 6e6 * std::sqrt(3.) / 2,
                 1e-14);
  check_relative("fully softened beyond the softening strain",
                 yield_stress(y, 0, 2., 0),
                 2e6 * std::sqrt(3.) / 2,
                 1e-14);
  YieldParameters cut{1e7};
  cut.tensile_strength = 1e6;
  check_relative("tension cut-off: tau_y <= p + T at p = 2 MPa",
                 yield_stress(cut, 2e6, 0, 0),
                 3e6,
                 1e-14);
  check_relative("tension cut-off: the floor beyond the tensile strength",
                 yield_stress(cut, -5e6, 0, 1e3),
                 1e3,
                 1e-14);

  // Stress build-up under constant pure shear (Gerya & Yuen 2007).
  const double e_paper20  = build_up_error(StressUpdate::paper, alpha / 20);
  const double e_paper40  = build_up_error(StressUpdate::paper, alpha / 40);
  const double e_paper100 = build_up_error(StressUpdate::paper, alpha / 100);
  const double e_exp20    = build_up_error(StressUpdate::exponential, alpha / 20);
  std::printf("build-up: largest relative error, paper scheme: dte = alpha/20 %.3e, "
              "alpha/100 %.3e; exponential, alpha/20 %.3e\n",
              e_paper20,
              e_paper100,
              e_exp20);
  check_near("the paper's update is first order in dte", std::log2(e_paper20 / e_paper40), 1, 0.15);
  check_near("the exponential update is exact for a constant strain rate", e_exp20, 0, 1e-12);
  check_relative("200 MPa after 250 kyr (Gerya & Yuen)",
                 2 * eta * 1e-14 * (1 - std::exp(-250e3 * 3.15576e7 / alpha)) / 1e6,
                 199.93,
                 1e-4);
  return summary();
}

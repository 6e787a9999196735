// Creep laws point by point, without a mesh (doc/rheology.md, creep laws):
// dislocation and diffusion creep against their formulas, their strain-rate
// derivatives against finite differences, the harmonic sum of mechanisms,
// clipped and smooth viscosity bounds, and the composite law of
// CompositeMaterials (diffusion + dislocation + plastic) at single points.

#include "check.h"

#include <cmath>
#include <functional>
#include <limits>
#include <strata/rheology/composite_materials.h>
#include <strata/rheology/creep.h>

using namespace strata;
using namespace strata::Rheology;
using namespace strata::test;

namespace
{
  const double R = 8.31446261815324;

  /** A central difference of @p f at @p x. */
  double
  derivative(const std::function<double(double)> &f, const double x)
  {
    const double h = 1e-5 * x;
    return (f(x + h) - f(x - h)) / (2 * h);
  }

  CreepParameters
  olivine_dislocation()
  {
    CreepParameters law;
    law.prefactor         = 1.1e-16;
    law.stress_exponent   = 3.5;
    law.activation_energy = 530e3;
    law.activation_volume = 1.4e-5;
    return law;
  }

  CreepParameters
  olivine_diffusion()
  {
    CreepParameters law;
    law.prefactor           = 3e-18;
    law.grain_size_exponent = 3;
    law.activation_energy   = 375e3;
    law.activation_volume   = 6e-6;
    return law;
  }

  CreepState
  mantle_state(const double edot)
  {
    CreepState s;
    s.strain_rate = edot;
    s.pressure    = 3e9;
    s.temperature = 1600;
    s.grain_size  = 1e-3;
    return s;
  }

  /** One material with the given parts and every per-material list filled. */
  MaterialParameters
  one_material(const bool viscous, const bool diffusion, const bool dislocation, const bool plastic)
  {
    MaterialParameters p;
    p.names                 = {"mantle"};
    p.density               = {3300.};
    p.viscosity             = {1e21};
    p.density_expression    = {""};
    p.viscosity_expression  = {""};
    p.viscous               = {viscous};
    p.diffusion             = {diffusion};
    p.dislocation           = {dislocation};
    p.diffusion_law         = {olivine_diffusion()};
    p.dislocation_law       = {olivine_dislocation()};
    p.grain_size            = {1e-3};
    p.elastic               = {false};
    p.plastic               = {plastic};
    p.shear_modulus         = {0.};
    p.yield                 = {YieldParameters()};
    p.yield[0].cohesion     = 1e6;
    p.stress_exponent       = {1.};
    p.reference_strain_rate = {1e-15};
    p.temperature_factor    = {0.};
    p.bulk_viscosity        = {0.};
    return p;
  }

  /** The viscosity of @p materials at a point in pure shear at rate @p edot
   * (the second invariant), 3 GPa and 1600 K; with @p derivative, its
   * d eta / d edot (MaterialOutputs::viscosity_derivative) instead. */
  double
  viscosity_at(const CompositeMaterials<2> &materials,
               const double                 edot,
               const bool                   derivative  = false,
               const double                 pressure    = 3e9,
               const bool                   by_pressure = false)
  {
    MaterialInputs<2> in;
    in.position = {dealii::Point<2>(0.5, 0.5)};
    in.material = {0};
    dealii::SymmetricTensor<2, 2> D;
    D[0][0]            = edot;
    D[1][1]            = -edot;
    in.strain_rate     = {D};
    in.spin            = {dealii::Tensor<2, 2>()};
    in.pressure        = {pressure};
    in.temperature     = {1600.};
    in.history         = {nullptr};
    in.want_derivative = derivative;
    MaterialOutputs<2> out;
    materials.evaluate(in, out);
    if (derivative && by_pressure)
      return out.viscosity_pressure_derivative[0];
    return derivative ? out.viscosity_derivative[0] : out.viscosity[0];
  }

  /** d eta / d edot of @p materials at @p edot against a central difference. */
  void
  check_derivative(const std::string           &what,
                   const CompositeMaterials<2> &materials,
                   const double                 edot)
  {
    check_relative(what,
                   viscosity_at(materials, edot, true),
                   derivative([&](double e) { return viscosity_at(materials, e); }, edot),
                   1e-7);
  }
} // namespace

int
main()
{
  // Dislocation creep: eta = A^(-1/n) edot^((1-n)/n) exp((E + pV)/(nRT)) / 2.
  {
    const auto   law = olivine_dislocation();
    const double n = law.stress_exponent, edot = 1e-15;
    const double expected = 0.5 * std::pow(law.prefactor, -1 / n) * std::pow(edot, (1 - n) / n) *
                            std::exp((530e3 + 3e9 * 1.4e-5) / (n * R * 1600));
    const auto eta = creep_viscosity(law, mantle_state(edot));
    check_relative("dislocation creep viscosity", eta.value, expected, 1e-13);
    check_relative("dislocation creep d eta / d edot",
                   eta.derivative,
                   derivative([&](double e) { return creep_viscosity(law, mantle_state(e)).value; },
                              edot),
                   1e-8);
    // The stress it gives obeys the flow law it was written from.
    const double tau = 2 * eta.value * edot;
    check_relative("dislocation: edot = A tau^n exp(-(E + pV)/(RT))",
                   law.prefactor * std::pow(tau, n) *
                     std::exp(-(530e3 + 3e9 * 1.4e-5) / (R * 1600)),
                   edot,
                   1e-12);
  }

  // Diffusion creep: eta = A^-1 d^m exp((E + pV)/(RT)) / 2, independent of edot.
  {
    const auto   law = olivine_diffusion();
    const double expected =
      0.5 / law.prefactor * std::pow(1e-3, 3) * std::exp((375e3 + 3e9 * 6e-6) / (R * 1600));
    const auto eta = creep_viscosity(law, mantle_state(1e-14));
    check_relative("diffusion creep viscosity", eta.value, expected, 1e-13);
    check_near("diffusion creep does not depend on edot", eta.derivative, 0., 0.);
    CreepState hot  = mantle_state(1e-14);
    hot.temperature = 0;
    check_true("E > 0 at T = 0: infinite viscosity", std::isinf(creep_viscosity(law, hot).value));
  }

  // Harmonic sum: strain rates add at one stress.
  {
    const auto sum_at = [](const double e)
    {
      return harmonic_sum(creep_viscosity(olivine_diffusion(), mantle_state(e)),
                          creep_viscosity(olivine_dislocation(), mantle_state(e)));
    };
    const double edot = 3e-15;
    const auto   a    = creep_viscosity(olivine_diffusion(), mantle_state(edot));
    const auto   b    = creep_viscosity(olivine_dislocation(), mantle_state(edot));
    check_relative("harmonic sum", sum_at(edot).value, 1 / (1 / a.value + 1 / b.value), 1e-14);
    check_relative("harmonic sum d eta / d edot",
                   sum_at(edot).derivative,
                   derivative([&](double e) { return sum_at(e).value; }, edot),
                   1e-8);
    const ViscosityWithDerivative infinite{std::numeric_limits<double>::infinity(), 0.};
    check_relative("an infinite viscosity drops out", harmonic_sum(infinite, a).value, a.value, 0.);
  }

  // Bounds.
  {
    const double lo = 1e18, hi = 1e24;
    check_near("clip: below the minimum",
               bound_viscosity(1e17, lo, hi, BoundsForm::clip).value,
               lo,
               0.);
    check_near("clip: above the maximum",
               bound_viscosity(1e25, lo, hi, BoundsForm::clip).value,
               hi,
               0.);
    check_near("clip: derivative 0 outside",
               bound_viscosity(1e25, lo, hi, BoundsForm::clip).derivative,
               0.,
               0.);
    check_true("clip: NaN stays NaN",
               std::isnan(bound_viscosity(std::nan(""), lo, hi, BoundsForm::clip).value));
    check_relative("smooth: eta_min + 1 / (1 / eta + 1 / eta_max)",
                   bound_viscosity(1e21, lo, hi, BoundsForm::smooth).value,
                   lo + 1 / (1e-21 + 1 / hi),
                   1e-14);
    check_relative("smooth: derivative",
                   bound_viscosity(1e21, lo, hi, BoundsForm::smooth).derivative,
                   derivative([&](double e)
                              { return bound_viscosity(e, lo, hi, BoundsForm::smooth).value; },
                              1e21),
                   1e-8);
    check_relative(
      "smooth: eta -> infinity gives eta_min + eta_max",
      bound_viscosity(std::numeric_limits<double>::infinity(), lo, hi, BoundsForm::smooth).value,
      lo + hi,
      1e-14);
    check_relative("smooth: eta -> 0 gives eta_min",
                   bound_viscosity(1e-30, lo, hi, BoundsForm::smooth).value,
                   lo,
                   1e-14);
    check_relative("smooth without bounds is eta",
                   bound_viscosity(1e21, 0, 0, BoundsForm::smooth).value,
                   1e21,
                   0.);
  }

  // The composite law at points: diffusion + dislocation in parallel, then
  // the yield return.
  {
    const CompositeMaterials<2> creep(one_material(false, true, true, false), HistorySlots());
    check_true("dislocation creep with n > 1 is nonlinear", creep.is_nonlinear());
    const double edot = 1e-15;
    const auto   a    = creep_viscosity(olivine_diffusion(), mantle_state(edot));
    const auto   b    = creep_viscosity(olivine_dislocation(), mantle_state(edot));
    check_relative("diffusion + dislocation at a point",
                   viscosity_at(creep, edot),
                   1 / (1 / a.value + 1 / b.value),
                   1e-13);
    check_relative("viscous + diffusion + dislocation adds 1 / eta0",
                   viscosity_at(CompositeMaterials<2>(one_material(true, true, true, false),
                                                      HistorySlots()),
                                edot),
                   1 / (1 / 1e21 + 1 / a.value + 1 / b.value),
                   1e-13);

    const CompositeMaterials<2> plastic(one_material(false, true, true, true), HistorySlots());
    const double                fast = 1e-12; // 2 eta edot far above the 100 MPa yield stress
    check_relative("above yield: 2 eta edot = tau_y",
                   2 * viscosity_at(plastic, fast) * fast,
                   1e6,
                   1e-12);
    check_relative("below yield the creep law is unchanged",
                   viscosity_at(plastic, 1e-17),
                   viscosity_at(creep, 1e-17),
                   1e-14);

    auto bounded_parameters              = one_material(false, false, true, false);
    bounded_parameters.maximum_viscosity = {1e22};
    bounded_parameters.minimum_viscosity = {1e18};
    bounded_parameters.bounds_form       = BoundsForm::smooth;
    const CompositeMaterials<2> bounded(bounded_parameters, HistorySlots());
    const double raw = creep_viscosity(olivine_dislocation(), mantle_state(1e-18)).value;
    check_derivative("d eta / d edot: diffusion + dislocation", creep, 3e-15);
    check_derivative("d eta / d edot: yielding", plastic, fast);
    check_derivative("d eta / d edot: below yield", plastic, 1e-17);
    check_derivative("d eta / d edot: smooth bounds", bounded, 1e-18);
    // Drucker-Prager (phi = 30 degrees) yielding within smooth bounds:
    // d eta / d p = b'(eta_p) sin(phi) / (2 edot); below yield, 0.
    // A viscous 1e21 Pa s law yields above edot = 2.9e-15 (tau_y = 5.9 MPa).
    auto friction_parameters                    = one_material(true, false, false, true);
    friction_parameters.maximum_viscosity       = {1e22};
    friction_parameters.minimum_viscosity       = {1e18};
    friction_parameters.bounds_form             = BoundsForm::smooth;
    friction_parameters.yield[0].friction_angle = dealii::numbers::PI / 6;
    const CompositeMaterials<2> friction(friction_parameters, HistorySlots());
    for (const double edot : {1e-14, 1e-12})
      check_relative(std::string("d eta / d p: Drucker-Prager yielding at edot = ") +
                       (edot < 1e-13 ? "1e-14" : "1e-12"),
                     viscosity_at(friction, edot, true, 1e7, true),
                     derivative([&](double p) { return viscosity_at(friction, edot, false, p); },
                                1e7),
                     1e-7);
    check_true("d eta / d p: below yield", viscosity_at(friction, 1e-16, true, 1e7, true) == 0);
    check_relative("smooth bounds on the creep law",
                   viscosity_at(bounded, 1e-18),
                   1e18 + 1 / (1 / raw + 1e-22),
                   1e-13);
  }

  // The power law eta0 (edot / edot_ref)^(1/n - 1) with eta0 = 1, edot_ref = 1
  // is dislocation creep with A = 2^-n and E = V = 0.
  {
    auto viscous_parameters                             = one_material(true, false, false, false);
    viscous_parameters.viscosity                        = {1.};
    viscous_parameters.stress_exponent                  = {3.};
    viscous_parameters.reference_strain_rate            = {1.};
    auto dislocation_parameters                         = one_material(false, false, true, false);
    dislocation_parameters.dislocation_law[0]           = CreepParameters();
    dislocation_parameters.dislocation_law[0].prefactor = 0.125;
    dislocation_parameters.dislocation_law[0].stress_exponent = 3;
    dislocation_parameters.reference_strain_rate              = {1.};
    const CompositeMaterials<2> viscous(viscous_parameters, HistorySlots());
    const CompositeMaterials<2> dislocation(dislocation_parameters, HistorySlots());
    for (const double edot : {1e-3, 0.7, 20.})
      check_relative("dislocation A = 2^-n equals the viscous power law",
                     viscosity_at(dislocation, edot),
                     viscosity_at(viscous, edot),
                     1e-14);
    check_derivative("d eta / d edot: power law", viscous, 0.7);
    check_relative("edot = 0: the reference strain rate stands in",
                   viscosity_at(dislocation, 0.),
                   viscosity_at(dislocation, 1.),
                   1e-14);
  }

  // A creep law without bounds whose viscosity is infinite gives NaN (for
  // the solution's NaN check), not an infinite matrix entry.
  {
    auto                        cold = one_material(false, true, false, false);
    const CompositeMaterials<2> materials(cold, HistorySlots());
    MaterialInputs<2>           in;
    in.position    = {dealii::Point<2>(0.5, 0.5)};
    in.material    = {0};
    in.strain_rate = {dealii::SymmetricTensor<2, 2>()};
    in.spin        = {dealii::Tensor<2, 2>()};
    in.pressure    = {0.};
    in.temperature = {0.};
    in.history     = {nullptr};
    MaterialOutputs<2> out;
    materials.evaluate(in, out);
    check_true("E > 0 at T = 0 without bounds: NaN", std::isnan(out.viscosity[0]));
  }
  return failures == 0 ? 0 : 1;
}

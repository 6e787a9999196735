#pragma once

#include <string>

namespace strata::Rheology
{
  /**
   * One thermally activated creep mechanism (doc/rheology.md, creep laws;
   * doc/method.md section 1), written for the second invariants of the
   * deviatoric stress and strain rate:
   *   edot_II = A tau_II^n d^(-m) exp(-(E + p V) / (R T)),
   * so that with tau_II = 2 eta edot_II
   *   eta = 1/2 A^(-1/n) d^(m/n) edot_II^((1-n)/n) exp((E + p V) / (n R T)).
   * Diffusion creep is n = 1 (linear in the stress, grain-size dependent),
   * dislocation creep m = 0.
   */
  struct CreepParameters
  {
    /** A (Pa^-n m^m / s). */
    double prefactor = 0;
    /** n (dimensionless, >= 1). */
    double stress_exponent = 1;
    /** m (dimensionless). */
    double grain_size_exponent = 0;
    /** E (J/mol). */
    double activation_energy = 0;
    /** V (m^3/mol). */
    double activation_volume = 0;
  };

  /** Where a creep law is evaluated. */
  struct CreepState
  {
    /** edot_II (1/s), > 0. */
    double strain_rate = 0;
    /** p (Pa), positive in compression. */
    double pressure = 0;
    /** T (K); only read when E + p V is not 0. */
    double temperature = 0;
    /** d (m); only read when m is not 0. */
    double grain_size = 1;
    /** R (J/(mol K)). */
    double gas_constant = 8.31446261815324;
  };

  /** A viscosity and its derivative with respect to the strain rate
   * invariant, the part of the tangent a Newton solver needs. */
  struct ViscosityWithDerivative
  {
    double value = 0;
    /** d eta / d edot_II (Pa s^2). */
    double derivative = 0;
  };

  /** The creep law's viscosity at @p state (formula above); infinite where
   * the exponential overflows, and where T = 0 with E + p V > 0. */
  ViscosityWithDerivative
  creep_viscosity(const CreepParameters &law, const CreepState &state);

  /** The viscosity of mechanisms acting together at one stress (their strain
   * rates add): 1 / eta = 1 / eta_a + 1 / eta_b, with its derivative. An
   * infinite viscosity drops out. */
  ViscosityWithDerivative
  harmonic_sum(const ViscosityWithDerivative &a, const ViscosityWithDerivative &b);

  /** How 'Minimum viscosity' and 'Maximum viscosity' bound the effective
   * viscosity. */
  enum class BoundsForm
  {
    /** max(eta_min, min(eta, eta_max)): exact bounds with kinks. */
    clip,
    /** eta_min + 1 / (1 / eta + 1 / eta_max): smooth (differentiable) in
     * eta, always above eta_min and below eta_min + eta_max; close to eta
     * where eta_min << eta << eta_max. */
    smooth
  };

  BoundsForm
  parse_bounds_form(const std::string &name);

  /** @p eta bounded by @p minimum and @p maximum (0: no bound) in the form
   * @p form, with the derivative d eta_bounded / d eta. */
  ViscosityWithDerivative
  bound_viscosity(double eta, double minimum, double maximum, BoundsForm form);
} // namespace strata::Rheology

#include <cmath>
#include <limits>
#include <stdexcept>
#include <strata/rheology/creep.h>

namespace strata::Rheology
{
  ViscosityWithDerivative
  creep_viscosity(const CreepParameters &law, const CreepState &state)
  {
    const double n = law.stress_exponent;
    // In logarithms, so that large activation terms and small prefactors do
    // not overflow on the way to a finite viscosity.
    double log_eta =
      std::log(0.5) - std::log(law.prefactor) / n + (1. - n) / n * std::log(state.strain_rate);
    if (law.grain_size_exponent != 0)
      log_eta += law.grain_size_exponent / n * std::log(state.grain_size);
    const double activation = law.activation_energy + state.pressure * law.activation_volume;
    if (activation != 0)
    {
      if (state.temperature > 0)
        log_eta += activation / (n * state.gas_constant * state.temperature);
      else
        log_eta = activation > 0 ? std::numeric_limits<double>::infinity() :
                                   -std::numeric_limits<double>::infinity();
    }
    ViscosityWithDerivative eta;
    eta.value      = std::exp(log_eta);
    eta.derivative = std::isfinite(eta.value) ? eta.value * (1. - n) / (n * state.strain_rate) : 0.;
    return eta;
  }

  ViscosityWithDerivative
  harmonic_sum(const ViscosityWithDerivative &a, const ViscosityWithDerivative &b)
  {
    if (std::isinf(a.value))
      return b;
    if (std::isinf(b.value))
      return a;
    ViscosityWithDerivative sum;
    sum.value = a.value * b.value / (a.value + b.value);
    // d(1/eta) = -eta_a'/eta_a^2 - eta_b'/eta_b^2.
    const double ra = sum.value / a.value, rb = sum.value / b.value;
    sum.derivative = ra * ra * a.derivative + rb * rb * b.derivative;
    return sum;
  }

  BoundsForm
  parse_bounds_form(const std::string &name)
  {
    if (name == "clip")
      return BoundsForm::clip;
    if (name == "smooth")
      return BoundsForm::smooth;
    throw std::invalid_argument("unknown viscosity bounds form '" + name + "'");
  }

  ViscosityWithDerivative
  bound_viscosity(const double     eta,
                  const double     minimum,
                  const double     maximum,
                  const BoundsForm form)
  {
    ViscosityWithDerivative b{eta, 1.};
    if (form == BoundsForm::clip)
    {
      if (maximum > 0 && eta > maximum) // a NaN stays NaN, for the NaN check
        b = {maximum, 0.};
      if (minimum > 0 && eta < minimum)
        b = {minimum, 0.};
      return b;
    }
    if (maximum > 0)
    {
      if (std::isinf(eta))
        b = {maximum, 0.};
      else
      {
        const double h = eta * maximum / (eta + maximum);
        b              = {h, (h / eta) * (h / eta)};
      }
    }
    b.value += minimum;
    return b;
  }
} // namespace strata::Rheology

#include <algorithm>
#include <cmath>
#include <strata/rheology/plasticity.h>
#include <strata/rheology/viscoelasticity.h>

namespace strata::Rheology
{
  double
  yield_stress(const YieldParameters &y,
               const double           p,
               const double           plastic_strain,
               const double           floor)
  {
    double C = y.cohesion;
    if (y.softening_strain > 0)
      C += (y.softened_cohesion - y.cohesion) *
           std::min(std::max(plastic_strain, 0.) / y.softening_strain, 1.);
    double tau = C * std::cos(y.friction_angle) + p * std::sin(y.friction_angle);
    if (y.tensile_strength >= 0)
      tau = std::min(tau, p + y.tensile_strength);
    return std::max(tau, floor);
  }

  double
  yield_stress_pressure_derivative(const YieldParameters &y,
                                   const double           p,
                                   const double           plastic_strain,
                                   const double           floor)
  {
    const double tau = yield_stress(y, p, plastic_strain, floor);
    if (tau <= floor)
      return 0.;
    // The branch that gave tau: the cut-off p + T, or C cos(phi) + p sin(phi).
    if (y.tensile_strength >= 0 && tau == p + y.tensile_strength)
      return 1.;
    return std::sin(y.friction_angle);
  }

  template <int dim>
  YieldReturn<dim>
  yield_return(const double                           eta_eff,
               const dealii::SymmetricTensor<2, dim> &D,
               const dealii::SymmetricTensor<2, dim> &S,
               const double                           tau_yield)
  {
    const dealii::SymmetricTensor<2, dim> D_eff = D + S / (2. * eta_eff);
    const double                          trial = second_invariant<dim>(2. * eta_eff * D_eff);
    if (trial <= tau_yield)
      return {eta_eff, S, false, 0.};
    const double ratio = tau_yield / trial;
    const double norm  = std::sqrt(2. * (D_eff * D_eff)); // |D_eff|
    return {eta_eff * ratio, ratio * S, true, norm * (1. - ratio)};
  }

  template YieldReturn<2>
  yield_return<2>(double,
                  const dealii::SymmetricTensor<2, 2> &,
                  const dealii::SymmetricTensor<2, 2> &,
                  double);
  template YieldReturn<3>
  yield_return<3>(double,
                  const dealii::SymmetricTensor<2, 3> &,
                  const dealii::SymmetricTensor<2, 3> &,
                  double);
} // namespace strata::Rheology

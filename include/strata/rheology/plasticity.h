#pragma once

#include <deal.II/base/symmetric_tensor.h>

namespace strata::Rheology
{
  /**
   * Yield parameters of one material (doc/method.md section 6;
   * doc/rheology.md).
   * Drucker-Prager in its plane-strain form, tau_y = C cos(phi) + p sin(phi),
   * which is von Mises (tau_y = C) for phi = 0; the cohesion C softens
   * linearly with the accumulated plastic strain; with a tension cut-off T
   * the largest principal stress -p + |tau| cannot exceed T.
   */
  struct YieldParameters
  {
    /** Cohesion C (Pa); for phi = 0 the yield stress. */
    double cohesion = 0;
    /** Friction angle phi (radians). */
    double friction_angle = 0;
    /** Cohesion after softening (Pa) and the plastic strain over which C
     * falls to it (0: no softening). */
    double softened_cohesion = 0;
    double softening_strain  = 0;
    /** Tensile strength T (Pa); negative: no tension cut-off. */
    double tensile_strength = -1;
  };

  /**
   * The yield stress at pressure @p p (positive in compression) and plastic
   * strain @p plastic_strain, never below @p floor (> 0, so that the
   * effective viscosity stays positive).
   */
  double
  yield_stress(const YieldParameters &yield, double p, double plastic_strain, double floor);

  /**
   * d tau_y / d p of yield_stress() at the same arguments: sin(phi) on the
   * Drucker-Prager surface, 1 on the tension cut-off, 0 at the floor (the
   * pressure's part of the Newton tangent, doc/method.md section 9).
   */
  double
  yield_stress_pressure_derivative(const YieldParameters &yield,
                                   double                 p,
                                   double                 plastic_strain,
                                   double                 floor);

  /** The outcome of limiting a viscoelastic stress prediction by yield. */
  template <int dim>
  struct YieldReturn
  {
    /** eta' (<= eta_eff): the viscosity of the solve. */
    double viscosity;
    /** S' = (eta' / eta_eff) S: the memory term of the solve. */
    dealii::SymmetricTensor<2, dim> memory;
    bool                            yielding;
    /** |D_p| = |D_eff| (1 - eta'/eta_eff), the plastic strain rate
     * magnitude in the paper's norm |D| = sqrt(2 D : D). */
    double plastic_strain_rate;
  };

  /**
   * The paper's yield return (eq. 33-36): with the prediction
   * tau = 2 eta_eff D + S = 2 eta_eff D_eff, D_eff = D + S / (2 eta_eff),
   * a stress beyond the yield surface is scaled back onto it by the
   * viscosity eta' = tau_y / |D_eff|, so that tau = 2 eta' D_eff has
   * |tau| = tau_y exactly.
   */
  template <int dim>
  YieldReturn<dim>
  yield_return(double                                 eta_eff,
               const dealii::SymmetricTensor<2, dim> &D,
               const dealii::SymmetricTensor<2, dim> &S,
               double                                 tau_yield);
} // namespace strata::Rheology

#pragma once

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <string>

namespace strata::Rheology
{
  /**
   * How the Maxwell stress is advanced over an elastic time step dte
   * (doc/method.md section 5; doc/rheology.md).
   *
   * With the relaxation time alpha = eta / mu, both schemes write the new
   * deviatoric stress as
   *   tau^{t+dte} = 2 eta_eff D^{t+dte} + S,
   * where S, the memory of the stored stress tau^t, is known before the
   * solve: the solver stays a viscous solver with viscosity eta_eff and a
   * right-hand side from S.
   */
  enum class StressUpdate
  {
    /** Moresi et al. (2003), eq. (24)-(27): a backward difference,
     * eta_eff = eta dte / (dte + alpha),
     * S = eta_eff / (mu dte) tau + eta_eff / mu (W tau - tau W).
     * First order in dte. */
    paper,
    /** The Maxwell equation integrated over dte with the rotation and the
     * driving strain rate taken separately:
     * eta_eff = eta (1 - e^{-dte/alpha}),
     * S = e^{-dte/alpha} R tau R^T with the rotation R = exp(dte W).
     * Exact for constant D and W that commute (D = 0: relaxation, rigid
     * rotation; W = 0: pure shear); otherwise, as in simple shear, first
     * order in dte (doc/method.md section 5.1). */
    exponential
  };

  StressUpdate
  parse_stress_update(const std::string &name);

  /** The viscosity of the viscous solve for a Maxwell material. */
  double
  maxwell_effective_viscosity(double eta, double mu, double dte, StressUpdate scheme);

  /** d eta_eff / d eta of maxwell_effective_viscosity() (the Newton tangent
   * of a viscoelastic law whose viscosity depends on the strain rate). */
  double
  maxwell_effective_viscosity_derivative(double eta, double mu, double dte, StressUpdate scheme);

  /** The memory term S of the stored stress @p tau under the spin @p W. */
  template <int dim>
  dealii::SymmetricTensor<2, dim>
  maxwell_memory(const dealii::SymmetricTensor<2, dim> &tau,
                 const dealii::Tensor<2, dim>          &W,
                 double                                 eta,
                 double                                 mu,
                 double                                 dte,
                 StressUpdate                           scheme);

  /** exp(t W) for a skew tensor W (a rotation): Rodrigues' formula. */
  template <int dim>
  dealii::Tensor<2, dim>
  rotation(const dealii::Tensor<2, dim> &W, double t);

  /** W tau - tau W, the Jaumann rotation term (symmetric for skew W). */
  template <int dim>
  dealii::SymmetricTensor<2, dim>
  jaumann_term(const dealii::SymmetricTensor<2, dim> &tau, const dealii::Tensor<2, dim> &W);

  /** The second invariant |A| = sqrt(A : A / 2) (the paper's |tau|). */
  template <int dim>
  double
  second_invariant(const dealii::SymmetricTensor<2, dim> &A);
} // namespace strata::Rheology

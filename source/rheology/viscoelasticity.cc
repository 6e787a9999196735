#include <cmath>
#include <deal.II/base/exceptions.h>
#include <strata/rheology/viscoelasticity.h>

namespace strata::Rheology
{
  StressUpdate
  parse_stress_update(const std::string &name)
  {
    if (name == "exponential")
      return StressUpdate::exponential;
    Assert(name == "paper", dealii::ExcMessage("unknown stress update " + name));
    return StressUpdate::paper;
  }

  double
  maxwell_effective_viscosity(const double       eta,
                              const double       mu,
                              const double       dte,
                              const StressUpdate scheme)
  {
    const double alpha = eta / mu;
    if (scheme == StressUpdate::exponential)
      return eta * -std::expm1(-dte / alpha);
    return eta * dte / (dte + alpha);
  }

  double
  maxwell_effective_viscosity_derivative(const double       eta,
                                         const double       mu,
                                         const double       dte,
                                         const StressUpdate scheme)
  {
    const double x = mu * dte / eta;
    if (scheme == StressUpdate::exponential)
      return -std::expm1(-x) - x * std::exp(-x); // d/d eta of eta (1 - e^-x)
    return 1. / ((1. + 1. / x) * (1. + 1. / x)); // (mu dte)^2 / (eta + mu dte)^2
  }

  template <int dim>
  dealii::SymmetricTensor<2, dim>
  jaumann_term(const dealii::SymmetricTensor<2, dim> &tau, const dealii::Tensor<2, dim> &W)
  {
    const dealii::Tensor<2, dim> t = tau;
    return dealii::symmetrize(W * t - t * W);
  }

  template <int dim>
  dealii::Tensor<2, dim>
  rotation(const dealii::Tensor<2, dim> &W, const double t)
  {
    // W = [w]_x for the axial vector w; exp(tW) = I + sin(a)/a tW
    // + (1 - cos(a))/a^2 (tW)^2 with a = t |w|.
    const dealii::Tensor<2, dim> A  = t * W;
    double                       a2 = 0;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i + 1; j < dim; ++j)
        a2 += A[i][j] * A[i][j];
    const double           a = std::sqrt(a2);
    dealii::Tensor<2, dim> R;
    for (unsigned int i = 0; i < dim; ++i)
      R[i][i] = 1;
    if (a < 1e-300)
      return R;
    const double s = a < 1e-4 ? 1 - a2 / 6 : std::sin(a) / a;
    const double c = a < 1e-4 ? 0.5 - a2 / 24 : (1 - std::cos(a)) / a2;
    return R + s * A + c * A * A;
  }

  template <int dim>
  dealii::SymmetricTensor<2, dim>
  maxwell_memory(const dealii::SymmetricTensor<2, dim> &tau,
                 const dealii::Tensor<2, dim>          &W,
                 const double                           eta,
                 const double                           mu,
                 const double                           dte,
                 const StressUpdate                     scheme)
  {
    if (scheme == StressUpdate::exponential)
    {
      const dealii::Tensor<2, dim> R = rotation(W, dte);
      const dealii::Tensor<2, dim> t = tau;
      return std::exp(-dte * mu / eta) * dealii::symmetrize(R * t * dealii::transpose(R));
    }
    const double eta_eff = maxwell_effective_viscosity(eta, mu, dte, scheme);
    return eta_eff / (mu * dte) * tau + eta_eff / mu * jaumann_term(tau, W);
  }

  template <int dim>
  double
  second_invariant(const dealii::SymmetricTensor<2, dim> &A)
  {
    return std::sqrt(0.5 * (A * A));
  }

  template dealii::SymmetricTensor<2, 2>
  jaumann_term<2>(const dealii::SymmetricTensor<2, 2> &, const dealii::Tensor<2, 2> &);
  template dealii::SymmetricTensor<2, 3>
  jaumann_term<3>(const dealii::SymmetricTensor<2, 3> &, const dealii::Tensor<2, 3> &);
  template dealii::Tensor<2, 2>
  rotation<2>(const dealii::Tensor<2, 2> &, double);
  template dealii::Tensor<2, 3>
  rotation<3>(const dealii::Tensor<2, 3> &, double);
  template dealii::SymmetricTensor<2, 2>
  maxwell_memory<2>(const dealii::SymmetricTensor<2, 2> &,
                    const dealii::Tensor<2, 2> &,
                    double,
                    double,
                    double,
                    StressUpdate);
  template dealii::SymmetricTensor<2, 3>
  maxwell_memory<3>(const dealii::SymmetricTensor<2, 3> &,
                    const dealii::Tensor<2, 3> &,
                    double,
                    double,
                    double,
                    StressUpdate);
  template double
  second_invariant<2>(const dealii::SymmetricTensor<2, 2> &);
  template double
  second_invariant<3>(const dealii::SymmetricTensor<2, 3> &);
} // namespace strata::Rheology

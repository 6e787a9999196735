#include <cmath>
#include <strata/core/dense_solve.h>
#include <strata/scenes/solkz_solution.h>
#include <vector>

namespace strata::Scenes
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;
  }

  SolKzSolution::SolKzSolution(const double       viscosity_contrast,
                               const double       k_m,
                               const unsigned int n,
                               const double       sigma)
      : B(0.5 * std::log(viscosity_contrast))
      , k_m(k_m)
      , k(n * pi)
      , sigma(sigma)
  {
    using C = std::complex<double>;
    // Re(mu_0) = Re(root) - B > 0 grows with z and Re(mu_1) < 0 decays: the
    // basis uses e^{mu_0 (z - 1)} and e^{mu_1 z}, both at most 1 in [0, 1],
    // which keeps the 4 x 4 system well conditioned.
    const C root = std::sqrt(C(B * B + k * k, 2. * B * k));
    mu[0]        = -B + root;
    mu[1]        = -B - root;

    // Particular solution of L[Phi] = Im(-sigma k e^{lambda z}).
    lambda    = C(-2. * B, k_m);
    const C l = lambda;
    const C P = l * l * l * l + 4. * B * l * l * l + (4. * B * B - 2. * k * k) * l * l -
                4. * B * k * k * l + k * k * (k * k + 4. * B * B);
    A = -sigma * k / P;

    // Phi(0) = Phi''(0) = Phi(1) = Phi''(1) = 0.
    std::vector<std::vector<double>> M;
    std::vector<double>              rhs;
    c.fill(0.);
    for (const double z : {0., 1.})
      for (const unsigned int d : {0u, 2u})
      {
        const C e0 = std::pow(mu[0], d) * std::exp(mu[0] * (z - 1.));
        const C e1 = std::pow(mu[1], d) * std::exp(mu[1] * z);
        M.push_back({e0.real(), e0.imag(), e1.real(), e1.imag()});
        rhs.push_back(-(A * std::pow(lambda, d) * std::exp(lambda * z)).imag());
      }
    const auto x = Core::solve_dense(M, rhs);
    for (unsigned int i = 0; i < 4; ++i)
      c[i] = x[i];
  }

  double
  SolKzSolution::Phi(const double z, const unsigned int n) const
  {
    const auto e0 = std::pow(mu[0], n) * std::exp(mu[0] * (z - 1.));
    const auto e1 = std::pow(mu[1], n) * std::exp(mu[1] * z);
    return c[0] * e0.real() + c[1] * e0.imag() + c[2] * e1.real() + c[3] * e1.imag() +
           (A * std::pow(lambda, n) * std::exp(lambda * z)).imag();
  }

  std::array<double, 2>
  SolKzSolution::velocity(const double x, const double z) const
  {
    return {{Phi(z, 1) * std::sin(k * x), -k * Phi(z, 0) * std::cos(k * x)}};
  }

  double
  SolKzSolution::pressure(const double x, const double z) const
  {
    return -std::exp(2. * B * z) / k *
           (Phi(z, 3) + 2. * B * Phi(z, 2) - k * k * Phi(z, 1) + 2. * B * k * k * Phi(z, 0)) *
           std::cos(k * x);
  }

  double
  SolKzSolution::viscosity(const double z) const
  {
    return std::exp(2. * B * z);
  }

  double
  SolKzSolution::density(const double x, const double z) const
  {
    return -sigma * std::sin(k_m * z) * std::cos(k * x);
  }
} // namespace strata::Scenes

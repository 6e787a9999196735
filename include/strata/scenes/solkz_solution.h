#pragma once

#include <array>
#include <complex>

namespace strata::Scenes
{
  /**
   * The analytic SolKz solution (Zhong 1996; Duretz et al. 2011), derived in
   * doc/benchmarks/solkz.md: unit square, free slip, viscosity
   * eta = exp(2 B z), density rho = -sigma sin(k_m z) cos(k x) with k = n pi,
   * gravity (0, -1). Defaults: B = ln(1e6)/2, k_m = 2, n = 3, sigma = 1.
   *
   * With psi = Phi(z) sin(k x) (u = psi_z, w = -psi_x), the stream-function
   * equation becomes the constant-coefficient ODE
   *   Phi'''' + 4B Phi''' + (4B^2 - 2k^2) Phi'' - 4B k^2 Phi'
   *     + k^2 (k^2 + 4B^2) Phi = -sigma k e^{-2Bz} sin(k_m z),
   * whose characteristic roots are -B +- sqrt(B^2 + k^2 +- 2iBk). Free slip
   * at z = 0, 1 gives Phi = Phi'' = 0. Then u = Phi' sin(kx),
   * w = -k Phi cos(kx), p = -(e^{2Bz}/k)(Phi''' + 2B Phi'' - k^2 Phi'
   * + 2B k^2 Phi) cos(kx), with zero mean. Pure math: no mesh.
   */
  class SolKzSolution
  {
  public:
    explicit SolKzSolution(double       viscosity_contrast = 1e6,
                           double       k_m                = 2.,
                           unsigned int n                  = 3,
                           double       sigma              = 1.);

    std::array<double, 2>
    velocity(double x, double z) const;

    double
    pressure(double x, double z) const;

    double
    viscosity(double z) const;

    double
    density(double x, double z) const;

    /** The n-th derivative (n <= 4) of Phi at z. */
    double
    Phi(double z, unsigned int n) const;

  private:
    double                B, k_m, k, sigma;
    std::complex<double>  mu[2];     // e^{mu_0 (z - 1)}, e^{mu_1 z}
    std::complex<double>  lambda, A; // particular: Im(A e^{lambda z})
    std::array<double, 4> c;         // Re/Im e^{mu_0 (z-1)}, Re/Im e^{mu_1 z}
  };
} // namespace strata::Scenes

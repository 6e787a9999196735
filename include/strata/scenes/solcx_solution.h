#pragma once

#include <array>

namespace strata::Scenes
{
  /**
   * The analytic SolCx solution (Zhong 1996; Duretz et al. 2011), derived in
   * doc/benchmarks/solcx.md: unit square, free slip everywhere, density
   * rho = sin(pi z) cos(pi x) under gravity (0, -1), viscosity eta_left for
   * x < x_jump and eta_right beyond.
   *
   * With the stream function psi = Psi(x) sin(pi z) (u = psi_z, w = -psi_x),
   * eta (D^2 - pi^2)^2 Psi = pi sin(pi x) in each half, so
   *   Psi = (a + b s) e^{pi s} + (c + d s) e^{-pi s} + sin(pi x)/(4 pi^3 eta),
   * s = x - x_jump. The eight coefficients follow from free slip at x = 0, 1
   * (Psi = Psi'' = 0) and continuity of velocity and traction at x_jump.
   * Then u = pi Psi cos(pi z), w = -Psi' sin(pi z) and
   * p = (eta (Psi''' - pi^2 Psi') + cos(pi x)) / pi * cos(pi z), which has
   * zero mean. Pure math: no mesh.
   */
  class SolCxSolution
  {
  public:
    SolCxSolution(double eta_left, double eta_right, double x_jump = 0.5);

    /** (u, w) at (x, z). */
    std::array<double, 2>
    velocity(double x, double z) const;

    double
    pressure(double x, double z) const;

    double
    viscosity(double x) const;

    static double
    density(double x, double z);

    /** The n-th derivative (n <= 4) of Psi at x. */
    double
    Psi(double x, unsigned int n) const;

  private:
    double                eta[2];
    double                x_jump;
    std::array<double, 8> coefficients; // a, b, c, d left, then right
  };
} // namespace strata::Scenes

// The SolCx analytic solution satisfies the Stokes equations, the free-slip
// conditions and the interface conditions, checked by finite differences.

#include "check.h"

#include <algorithm>
#include <cmath>
#include <strata/scenes/solcx_solution.h>

using strata::Scenes::SolCxSolution;
using namespace strata::test;

int
main()
{
  for (const auto &[jump, xj] : {std::pair{1e2, 0.5}, std::pair{1e6, 0.5}, std::pair{1e6, 1. / 3}})
  {
    const SolCxSolution s(1., jump, xj);
    const std::string   tag = " (jump " + std::to_string(jump) + " at " + std::to_string(xj) + ")";
    const double        h   = 1e-4;
    double              max_div = 0, max_momentum = 0, scale = 0, max_bc = 0;

    for (double x : {0.1, 0.23, 0.31, 0.37, 0.46, 0.54, 0.66, 0.81, 0.93})
      for (double z : {0.07, 0.31, 0.5, 0.72, 0.95})
      {
        const double eta = s.viscosity(x);
        auto         u   = [&](double a, double b) { return s.velocity(a, b); };
        const auto   c   = u(x, z);
        const auto   xp = u(x + h, z), xm = u(x - h, z);
        const auto   zp = u(x, z + h), zm = u(x, z - h);
        const double div = (xp[0] - xm[0]) / (2 * h) + (zp[1] - zm[1]) / (2 * h);
        const double px  = (s.pressure(x + h, z) - s.pressure(x - h, z)) / (2 * h);
        const double pz  = (s.pressure(x, z + h) - s.pressure(x, z - h)) / (2 * h);
        double       lap[2];
        for (unsigned int k = 0; k < 2; ++k)
          lap[k] = (xp[k] + xm[k] + zp[k] + zm[k] - 4 * c[k]) / (h * h);
        const double fz = -SolCxSolution::density(x, z);
        const double rx = -px + eta * lap[0];
        const double rz = -pz + eta * lap[1] + fz;
        max_div         = std::max(max_div, std::abs(div));
        max_momentum    = std::max({max_momentum, std::abs(rx), std::abs(rz)});
        scale           = std::max({scale, std::abs(px), std::abs(pz), std::abs(fz)});
      }
    for (double t : {0.1, 0.3, 0.6, 0.9})
      max_bc = std::max({max_bc,
                         std::abs(s.velocity(0, t)[0]),
                         std::abs(s.velocity(1, t)[0]),
                         std::abs(s.velocity(t, 0)[1]),
                         std::abs(s.velocity(t, 1)[1]),
                         std::abs(s.Psi(0, 2)),
                         std::abs(s.Psi(1, 2))});

    check_near("max |div u|" + tag, max_div, 0, 1e-8);
    check_near("max momentum residual / max term" + tag, max_momentum / scale, 0, 1e-5);
    check_near("free slip residual" + tag, max_bc, 0, 1e-12);

    // Interface: velocity and traction continuous at the jump.
    const double e = 1e-12, z = 0.3, pi = M_PI;
    const double l = xj - e, r = xj + e;
    const auto   ul = s.velocity(l, z), ur = s.velocity(r, z);
    check_near("jump of u at the interface" + tag, ul[0] - ur[0], 0, 1e-10);
    check_near("jump of w at the interface" + tag, ul[1] - ur[1], 0, 1e-10);
    const double txz_l = s.viscosity(l) * (s.Psi(l, 2) + pi * pi * s.Psi(l, 0));
    const double txz_r = s.viscosity(r) * (s.Psi(r, 2) + pi * pi * s.Psi(r, 0));
    check_near("jump of shear traction" + tag, txz_l - txz_r, 0, 1e-9);
    const double sxx_l =
      -s.pressure(l, z) + 2 * s.viscosity(l) * pi * s.Psi(l, 1) * std::cos(pi * z);
    const double sxx_r =
      -s.pressure(r, z) + 2 * s.viscosity(r) * pi * s.Psi(r, 1) * std::cos(pi * z);
    check_near("jump of normal traction" + tag, sxx_l - sxx_r, 0, 1e-9);
  }
  return summary();
}

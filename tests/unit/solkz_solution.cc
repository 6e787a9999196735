// The SolKz analytic solution satisfies the variable-viscosity Stokes
// equations and free slip, checked by finite differences.

#include "check.h"

#include <algorithm>
#include <cmath>
#include <strata/scenes/solkz_solution.h>

using strata::Scenes::SolKzSolution;
using namespace strata::test;

int
main()
{
  const SolKzSolution s;
  const double        h       = 1e-4;
  double              max_div = 0, max_residual = 0, scale = 0, max_bc = 0;

  // Velocity gradient by central differences.
  const auto grad = [&](double x, double z)
  {
    std::array<std::array<double, 2>, 2> g;
    const auto                           xp = s.velocity(x + h, z), xm = s.velocity(x - h, z);
    const auto                           zp = s.velocity(x, z + h), zm = s.velocity(x, z - h);
    for (unsigned int i = 0; i < 2; ++i)
    {
      g[i][0] = (xp[i] - xm[i]) / (2 * h);
      g[i][1] = (zp[i] - zm[i]) / (2 * h);
    }
    return g;
  };
  // Deviatoric stress tau = 2 eta eps(u).
  const auto tau = [&](double x, double z)
  {
    const auto                           g = grad(x, z);
    std::array<std::array<double, 2>, 2> t;
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int j = 0; j < 2; ++j)
        t[i][j] = s.viscosity(z) * (g[i][j] + g[j][i]);
    return t;
  };

  for (double x : {0.05, 0.21, 0.43, 0.6, 0.77, 0.94})
    for (double z : {0.06, 0.3, 0.52, 0.71, 0.9})
    {
      const auto g   = grad(x, z);
      max_div        = std::max(max_div, std::abs(g[0][0] + g[1][1]) / (std::abs(g[0][0]) + 1e-30));
      const double H = 1e-3; // outer difference of the stress
      const auto   txp = tau(x + H, z), txm = tau(x - H, z);
      const auto   tzp = tau(x, z + H), tzm = tau(x, z - H);
      const double px = (s.pressure(x + H, z) - s.pressure(x - H, z)) / (2 * H);
      const double pz = (s.pressure(x, z + H) - s.pressure(x, z - H)) / (2 * H);
      const double fz = -s.density(x, z);
      const double rx = (txp[0][0] - txm[0][0]) / (2 * H) + (tzp[0][1] - tzm[0][1]) / (2 * H) - px;
      const double rz =
        (txp[1][0] - txm[1][0]) / (2 * H) + (tzp[1][1] - tzm[1][1]) / (2 * H) - pz + fz;
      max_residual = std::max({max_residual, std::abs(rx), std::abs(rz)});
      scale        = std::max({scale, std::abs(px), std::abs(pz), std::abs(fz)});
    }
  for (double t : {0.1, 0.35, 0.6, 0.85})
    max_bc = std::max({max_bc,
                       std::abs(s.velocity(0, t)[0]),
                       std::abs(s.velocity(1, t)[0]),
                       std::abs(s.velocity(t, 0)[1]),
                       std::abs(s.velocity(t, 1)[1]),
                       std::abs(s.Phi(0, 2)),
                       std::abs(s.Phi(1, 2))});

  check_near("max |div u| / |du/dx|", max_div, 0, 1e-6);
  check_near("max momentum residual / max term", max_residual / scale, 0, 1e-4);
  check_near("free slip residual", max_bc, 0, 1e-12);
  check_relative("viscosity contrast top/bottom", s.viscosity(1) / s.viscosity(0), 1e6, 1e-12);
  return summary();
}

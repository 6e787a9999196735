// Core::solve_banded_spd against the dense solver: the 1D mass matrix of
// quadratic elements (half-bandwidth 2, what the consistent corner fluxes
// solve) and a tridiagonal matrix with a known solution; a matrix that is
// not positive definite is refused.

#include "check.h"

#include <cmath>
#include <stdexcept>
#include <strata/core/banded_solve.h>
#include <strata/core/dense_solve.h>
#include <vector>

using namespace strata;
using namespace strata::test;

int
main()
{
  // Quadratic elements on [0, 1] with 5 cells: 11 nodes, element mass
  // h/30 [4 2 -1; 2 16 2; -1 2 4].
  const unsigned int               n = 11, w = 2;
  const double                     h = 0.2;
  std::vector<std::vector<double>> band(n, std::vector<double>(2 * w + 1, 0.));
  std::vector<std::vector<double>> dense(n, std::vector<double>(n, 0.));
  const double                     m[3][3] = {{4, 2, -1}, {2, 16, 2}, {-1, 2, 4}};
  for (unsigned int c = 0; c < 5; ++c)
    for (unsigned int a = 0; a < 3; ++a)
      for (unsigned int b = 0; b < 3; ++b)
      {
        const unsigned int i = 2 * c + a, j = 2 * c + b;
        band[i][j + w - i] += h / 30 * m[a][b];
        dense[i][j] += h / 30 * m[a][b];
      }
  std::vector<double> rhs(n);
  for (unsigned int i = 0; i < n; ++i)
    rhs[i] = std::cos(3. * i) + 0.1 * i;
  const auto x     = Core::solve_banded_spd(band, rhs, w);
  const auto y     = Core::solve_dense(dense, rhs);
  double     worst = 0;
  for (unsigned int i = 0; i < n; ++i)
    worst = std::max(worst, std::abs(x[i] - y[i]) / std::max(1., std::abs(y[i])));
  check_near("Q2 mass matrix: banded against dense", worst, 0, 1e-12);

  // [2 -1; -1 2 -1; ...] x = b with x_i = i^2.
  const unsigned int               m2 = 8;
  std::vector<std::vector<double>> tri(m2, std::vector<double>(3, 0.));
  std::vector<double>              b(m2, 0.);
  for (unsigned int i = 0; i < m2; ++i)
  {
    tri[i][1] = 2;
    if (i > 0)
      tri[i][0] = -1;
    if (i + 1 < m2)
      tri[i][2] = -1;
  }
  for (unsigned int i = 0; i < m2; ++i)
    b[i] =
      2. * i * i - (i > 0 ? (i - 1.) * (i - 1.) : 0.) - (i + 1 < m2 ? (i + 1.) * (i + 1.) : 0.);
  const auto t  = Core::solve_banded_spd(tri, b, 1);
  double     tw = 0;
  for (unsigned int i = 0; i < m2; ++i)
    tw = std::max(tw, std::abs(t[i] - double(i) * i));
  check_near("tridiagonal, x_i = i^2", tw, 0, 1e-12);

  bool refused = false;
  try
  {
    Core::solve_banded_spd({{0, -1, 0}, {0, 1, 0}}, {1, 1}, 1);
  }
  catch (const std::runtime_error &)
  {
    refused = true;
  }
  check_true("a matrix that is not positive definite is refused", refused);
  return summary();
}

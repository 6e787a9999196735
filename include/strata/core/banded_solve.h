#pragma once

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace strata::Core
{
  /**
   * Solve A x = b for a symmetric positive definite band matrix of
   * half-bandwidth @p w, stored by rows: band[i][j - i + w] = A_ij for
   * |i - j| <= w. Gaussian elimination without pivoting (which such
   * matrices do not need), O(n w^2); throws std::runtime_error at a pivot
   * that is not positive (A not positive definite). For the mass matrix of
   * a boundary line (the consistent corner fluxes, doc/method.md section 7).
   */
  inline std::vector<double>
  solve_banded_spd(std::vector<std::vector<double>> band,
                   std::vector<double>              b,
                   const std::size_t                w)
  {
    const std::size_t n = b.size();
    for (std::size_t k = 0; k < n; ++k)
    {
      const double pivot = band[k][w];
      if (!(pivot > 0))
        throw std::runtime_error("solve_banded_spd: the matrix is not positive definite");
      for (std::size_t i = k + 1; i < std::min(n, k + w + 1); ++i)
      {
        const double factor = band[i][k + w - i] / pivot;
        for (std::size_t j = k; j < std::min(n, k + w + 1); ++j)
          band[i][j + w - i] -= factor * band[k][j + w - k];
        b[i] -= factor * b[k];
      }
    }
    std::vector<double> x(n);
    for (std::size_t k = n; k-- > 0;)
    {
      double s = b[k];
      for (std::size_t j = k + 1; j < std::min(n, k + w + 1); ++j)
        s -= band[k][j + w - k] * x[j];
      x[k] = s / band[k][w];
    }
    return x;
  }
} // namespace strata::Core

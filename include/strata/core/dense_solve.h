#pragma once

#include <cmath>
#include <complex>
#include <stdexcept>
#include <utility>
#include <vector>

namespace strata::Core
{
  /**
   * Solve the small dense system A x = b by Gaussian elimination with partial
   * pivoting (real or complex T). For the few-unknown systems of analytic
   * solutions; throws std::runtime_error if A is singular to working
   * precision.
   */
  template <typename T>
  std::vector<T>
  solve_dense(std::vector<std::vector<T>> A, std::vector<T> b)
  {
    const std::size_t n = b.size();
    for (std::size_t k = 0; k < n; ++k)
    {
      std::size_t pivot = k;
      for (std::size_t i = k + 1; i < n; ++i)
        if (std::abs(A[i][k]) > std::abs(A[pivot][k]))
          pivot = i;
      if (std::abs(A[pivot][k]) == 0.)
        throw std::runtime_error("solve_dense: singular matrix");
      std::swap(A[k], A[pivot]);
      std::swap(b[k], b[pivot]);
      for (std::size_t i = k + 1; i < n; ++i)
      {
        const T factor = A[i][k] / A[k][k];
        for (std::size_t j = k; j < n; ++j)
          A[i][j] -= factor * A[k][j];
        b[i] -= factor * b[k];
      }
    }
    std::vector<T> x(n);
    for (std::size_t k = n; k-- > 0;)
    {
      T sum = b[k];
      for (std::size_t j = k + 1; j < n; ++j)
        sum -= A[k][j] * x[j];
      x[k] = sum / A[k][k];
    }
    return x;
  }
} // namespace strata::Core

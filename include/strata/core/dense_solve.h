#pragma once

#include <algorithm>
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

  /** sum_k a[k] b[k] over two accumulators: two independent chains of
   * additions, which the processor overlaps. */
  inline double
  dot(const double *a, const double *b, const unsigned int m)
  {
    double       s0 = 0, s1 = 0;
    unsigned int k = 0;
    for (; k + 1 < m; k += 2)
    {
      s0 += a[k] * b[k];
      s1 += a[k + 1] * b[k + 1];
    }
    if (k < m)
      s0 += a[k] * b[k];
    return s0 + s1;
  }

  /**
   * Overwrite the lower triangle of the symmetric positive semi-definite
   * n x n matrix G (row-major) with its Cholesky factor L, G = L L^T; false
   * if a pivot falls to relative_pivot times G's largest diagonal entry or
   * below (G singular to that tolerance). The upper triangle is not read.
   */
  inline bool
  cholesky_factor(std::vector<double> &G, const unsigned int n, const double relative_pivot)
  {
    double scale = 0;
    for (unsigned int i = 0; i < n; ++i)
      scale = std::max(scale, G[i * n + i]);
    for (unsigned int j = 0; j < n; ++j)
    {
      double d = G[j * n + j];
      for (unsigned int k = 0; k < j; ++k)
        d -= G[j * n + k] * G[j * n + k];
      if (!(d > relative_pivot * scale))
        return false;
      d            = std::sqrt(d);
      G[j * n + j] = d;
      for (unsigned int i = j + 1; i < n; ++i)
      {
        double v = G[i * n + j];
        for (unsigned int k = 0; k < j; ++k)
          v -= G[i * n + k] * G[j * n + k];
        G[i * n + j] = v / d;
      }
    }
    return true;
  }

  /** Solve L L^T y = r in place, with L from cholesky_factor. */
  inline void
  cholesky_substitute(const std::vector<double> &L, double *r, const unsigned int n)
  {
    for (unsigned int i = 0; i < n; ++i)
    {
      double v = r[i];
      for (unsigned int k = 0; k < i; ++k)
        v -= L[i * n + k] * r[k];
      r[i] = v / L[i * n + i];
    }
    for (unsigned int i = n; i-- > 0;)
    {
      double v = r[i];
      for (unsigned int k = i + 1; k < n; ++k)
        v -= L[k * n + i] * r[k];
      r[i] = v / L[i * n + i];
    }
  }

  /**
   * Solve the symmetric positive semi-definite system G y = r (n x n,
   * row-major) by Cholesky; false if G is singular to working precision.
   * G is overwritten by its factor.
   */
  inline bool
  cholesky_solve(std::vector<double> &G, std::vector<double> &r, const unsigned int n)
  {
    if (!cholesky_factor(G, n, 1e-13))
      return false;
    cholesky_substitute(G, r.data(), n);
    return true;
  }
} // namespace strata::Core

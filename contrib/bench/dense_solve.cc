// Small dense solves: Strata's Core::solve_dense (Gaussian elimination, the analytic
// solutions: 4 and 8 unknowns, once per run) and Core::cholesky_solve (the weight
// fitting of Swarm::fit_weights: one solve per Newton step per cell, 1 to 64
// unknowns) against deal.II's LAPACKFullMatrix (compute_lu_factorization or
// compute_cholesky_factorization, then solve). doc/architecture.md ("Choices and
// why") has the numbers and the decision.
//
// Every solve starts from the assembled matrix, as in the code: ours copies it (the
// functions work in place), the library fills a LAPACKFullMatrix that is kept between
// solves (operator=(0) resets it to an unfactorised matrix).
//
// Build and run (the target is not built by default):
//   cmake -S . -B build -DSTRATA_BENCHMARKS=ON
//   cmake --build build --target bench_dense_solve
//   build/contrib/bench/bench_dense_solve            # best of 5, ns per solve
//   valgrind --tool=callgrind --callgrind-out-file=cg.out build/contrib/bench/bench_dense_solve
//   --once grep -h "^desc: Trigger\|^summary" cg.out.*     # instructions
// With --once every kernel does 100 solves, and under callgrind each is dumped as a
// profile part of its own (cg.out.1, ...) named "n=<n>-<lu|cholesky>-<ours|library>
// solves=100": its "summary:" line divided by 100 is the instructions per solve.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/vector.h>
#include <functional>
#include <random>
#include <strata/core/dense_solve.h>
#include <string>
#include <valgrind/callgrind.h>
#include <vector>

using namespace dealii;

namespace
{
  volatile double sink = 0;

  /** A symmetric positive definite n x n matrix A A^T (A: n x 2n), row-major. */
  std::vector<double>
  spd_matrix(const unsigned int n, std::mt19937 &random)
  {
    std::uniform_real_distribution<double> entry(0, 1);
    std::vector<double>                    A(n * 2 * n), G(n * n, 0.);
    for (double &a : A)
      a = entry(random);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        for (unsigned int k = 0; k < 2 * n; ++k)
          G[i * n + j] += A[i * 2 * n + k] * A[j * 2 * n + k];
    return G;
  }

  template <int n>
  __attribute__((noinline)) double
  kernel_lu_ours(const std::vector<std::vector<double>> &A,
                 const std::vector<double>              &b,
                 const unsigned int                      solves,
                 std::vector<double>                    &x)
  {
    double sum = 0;
    for (unsigned int s = 0; s < solves; ++s)
    {
      x = strata::Core::solve_dense(A, b);
      sum += x[0];
    }
    return sum;
  }

  template <int n>
  __attribute__((noinline)) double
  kernel_lu_library(const std::vector<std::vector<double>> &A,
                    const std::vector<double>              &b,
                    const unsigned int                      solves,
                    LAPACKFullMatrix<double>               &M,
                    Vector<double>                         &x)
  {
    double sum = 0;
    for (unsigned int s = 0; s < solves; ++s)
    {
      M = 0.;
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < n; ++j)
          M(i, j) = A[i][j];
      for (unsigned int i = 0; i < n; ++i)
        x[i] = b[i];
      M.compute_lu_factorization();
      M.solve(x);
      sum += x[0];
    }
    return sum;
  }

  template <int n>
  __attribute__((noinline)) double
  kernel_cholesky_ours(const std::vector<double> &G,
                       const std::vector<double> &b,
                       const unsigned int         solves,
                       std::vector<double>       &x)
  {
    double              sum = 0;
    std::vector<double> work;
    for (unsigned int s = 0; s < solves; ++s)
    {
      work = G;
      x    = b;
      if (!strata::Core::cholesky_solve(work, x, n))
        std::abort();
      sum += x[0];
    }
    return sum;
  }

  template <int n>
  __attribute__((noinline)) double
  kernel_cholesky_library(const std::vector<double> &G,
                          const std::vector<double> &b,
                          const unsigned int         solves,
                          LAPACKFullMatrix<double>  &M,
                          Vector<double>            &x)
  {
    double sum = 0;
    for (unsigned int s = 0; s < solves; ++s)
    {
      M = 0.;
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < n; ++j)
          M(i, j) = G[i * n + j];
      for (unsigned int i = 0; i < n; ++i)
        x[i] = b[i];
      M.compute_cholesky_factorization();
      M.solve(x);
      sum += x[0];
    }
    return sum;
  }

  double
  best_ns(const std::function<double()> &pass,
          const unsigned int             repetitions,
          const unsigned int             solves)
  {
    double best = 1e300;
    for (unsigned int r = 0; r < repetitions; ++r)
    {
      const auto start                                 = std::chrono::steady_clock::now();
      sink                                             = sink + pass();
      const std::chrono::duration<double, std::nano> t = std::chrono::steady_clock::now() - start;
      best                                             = std::min(best, t.count() / solves);
    }
    return best;
  }

  int failures = 0;

  template <int n>
  void
  run(const bool once)
  {
    std::mt19937                           random(n);
    std::uniform_real_distribution<double> entry(-1, 1);
    const std::vector<double>              G = spd_matrix(n, random);
    std::vector<double>                    b(n);
    for (double &v : b)
      v = entry(random);
    std::vector<std::vector<double>> A(n, std::vector<double>(n));
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        A[i][j] = G[i * n + j] + entry(random); // not symmetric: for LU
    LAPACKFullMatrix<double> M(n);
    Vector<double>           x_library(n);
    std::vector<double>      x_ours;

    // Same solutions? (relative to the size of the solution)
    const auto difference = [&]()
    {
      double worst = 0, size = 0;
      for (unsigned int i = 0; i < n; ++i)
      {
        worst = std::max(worst, std::abs(x_ours[i] - x_library[i]));
        size  = std::max(size, std::abs(x_ours[i]));
      }
      return worst / size;
    };
    kernel_lu_ours<n>(A, b, 1, x_ours);
    kernel_lu_library<n>(A, b, 1, M, x_library);
    const double lu_difference = difference();
    kernel_cholesky_ours<n>(G, b, 1, x_ours);
    kernel_cholesky_library<n>(G, b, 1, M, x_library);
    const double cholesky_difference = difference();
    const bool   ok                  = lu_difference < 1e-9 && cholesky_difference < 1e-9;
    if (!ok)
      ++failures;
    std::printf("# n = %d: relative difference of the solutions LU %.1e, Cholesky %.1e %s\n",
                n,
                lu_difference,
                cholesky_difference,
                ok ? "ok" : "FAIL");

    const unsigned int solves = once ? 100 : std::max(200, 2000000 / (n * n * n));
    if (once)
    {
      const auto count = [&](const std::string &what, const std::function<double()> &pass)
      {
        CALLGRIND_ZERO_STATS;
        sink = sink + pass();
        const std::string label =
          "n=" + std::to_string(n) + "-" + what + " solves=" + std::to_string(solves);
        CALLGRIND_DUMP_STATS_AT(label.c_str());
      };
      count("lu-ours", [&] { return kernel_lu_ours<n>(A, b, solves, x_ours); });
      count("lu-library", [&] { return kernel_lu_library<n>(A, b, solves, M, x_library); });
      count("cholesky-ours", [&] { return kernel_cholesky_ours<n>(G, b, solves, x_ours); });
      count("cholesky-library",
            [&] { return kernel_cholesky_library<n>(G, b, solves, M, x_library); });
      return;
    }
    const double lu_ours =
      best_ns([&] { return kernel_lu_ours<n>(A, b, solves, x_ours); }, 5, solves);
    const double lu_library =
      best_ns([&] { return kernel_lu_library<n>(A, b, solves, M, x_library); }, 5, solves);
    const double cholesky_ours =
      best_ns([&] { return kernel_cholesky_ours<n>(G, b, solves, x_ours); }, 5, solves);
    const double cholesky_library =
      best_ns([&] { return kernel_cholesky_library<n>(G, b, solves, M, x_library); }, 5, solves);
    std::printf("%3d  LU        %10.1f %10.1f %6.2f\n",
                n,
                lu_ours,
                lu_library,
                lu_library / lu_ours);
    std::printf("%3d  Cholesky  %10.1f %10.1f %6.2f\n",
                n,
                cholesky_ours,
                cholesky_library,
                cholesky_library / cholesky_ours);
  }
} // namespace

int
main(int argc, char **argv)
{
  const bool once = argc > 1 && std::strcmp(argv[1], "--once") == 0;
  std::printf("# ns per solve, best of 5: n, factorisation, ours, library, library/ours\n");
  run<3>(once);
  run<4>(once);
  run<6>(once);
  run<8>(once);
  run<10>(once);
  run<16>(once);
  run<64>(once);
  return failures == 0 ? 0 : 1;
}

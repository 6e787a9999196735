// The weight fit of Swarm::fit_weights on random particles in [-1, 1]^dim: the time
// per fit, and how often its cheap feasibility test (best_effort = false) agrees
// with the exact answer of non-negative least squares (best_effort = true returns
// true when the moments are met with w >= 0). doc/method.md sections 3.2 and 3.3
// quote the numbers.
//
// Build and run (the target is not built by default):
//   cmake -S . -B build -DSTRATA_BENCHMARKS=ON
//   cmake --build build --target bench_weight_fitting
//   build/contrib/bench/bench_weight_fitting

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <random>
#include <strata/swarm/weight_fitting.h>
#include <vector>

using namespace strata::Swarm;

namespace
{
  volatile double sink = 0;

  template <int dim>
  std::vector<dealii::Point<dim>>
  random_points(std::mt19937 &generator, const unsigned int n)
  {
    std::uniform_real_distribution<double> uniform(-1, 1);
    std::vector<dealii::Point<dim>>        points(n);
    for (auto &p : points)
      for (unsigned int d = 0; d < dim; ++d)
        p[d] = uniform(generator);
    return points;
  }

  /** A scheme's moments on [-1, 1]^dim (per unit volume, in the Legendre
   * basis only the constant has a non-zero mean) and equal reference
   * weights for n particles. */
  template <int dim>
  struct Problem
  {
    Problem(const WeightScheme scheme, const unsigned int n)
        : exponents(moment_exponents<dim>(scheme))
        , targets(exponents.size(), 0.)
        , w0(n, 1. / n)
    {
      targets[0] = 1;
    }

    bool
    fit(const std::vector<dealii::Point<dim>> &points, const bool best_effort)
    {
      return fit_weights<dim>(points, w0, exponents, targets, w, best_effort);
    }

    std::vector<std::array<unsigned int, dim>> exponents;
    std::vector<double>                        targets, w0, w;
  };

  /** Best of 5 rounds, microseconds per fit, over sets the cheap test finds
   * feasible (the common case in a run: one fit per cell and step). */
  template <int dim>
  void
  time_feasible(const WeightScheme scheme, const unsigned int n, const unsigned int repetitions)
  {
    Problem<dim>                                 problem(scheme, n);
    std::mt19937                                 generator(1);
    std::vector<std::vector<dealii::Point<dim>>> sets;
    for (unsigned int tries = 0; sets.size() < 200 && tries < 100000; ++tries)
    {
      auto points = random_points<dim>(generator, n);
      if (problem.fit(points, false))
        sets.push_back(points);
    }
    if (sets.empty())
      return;
    double best = 1e300;
    for (unsigned int round = 0; round < 5; ++round)
    {
      const auto start = std::chrono::steady_clock::now();
      for (unsigned int r = 0; r < repetitions; ++r)
      {
        problem.fit(sets[r % sets.size()], false);
        sink = sink + problem.w[0];
      }
      best =
        std::min(best,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::printf("%dD %-16s %4u particles: %8.2f us per feasible fit\n",
                dim,
                to_string(scheme).c_str(),
                n,
                1e6 * best / repetitions);
  }

  template <int dim>
  void
  agreement(const WeightScheme scheme, const unsigned int n, const unsigned int sets)
  {
    Problem<dim> problem(scheme, n);
    std::mt19937 generator(2);
    unsigned int feasible = 0, false_infeasible = 0, false_feasible = 0;
    for (unsigned int s = 0; s < sets; ++s)
    {
      const auto points = random_points<dim>(generator, n);
      const bool cheap  = problem.fit(points, false);
      const bool exact  = problem.fit(points, true);
      feasible += exact;
      false_infeasible += exact && !cheap;
      false_feasible += cheap && !exact;
    }
    std::printf("%dD %-16s %4u particles: %5u of %5u feasible; the cheap test calls %u "
                "of them infeasible and %u infeasible ones feasible\n",
                dim,
                to_string(scheme).c_str(),
                n,
                feasible,
                sets,
                false_infeasible,
                false_feasible);
  }
} // namespace

int
main()
{
  for (const unsigned int n : {20u, 30u, 40u})
    time_feasible<2>(WeightScheme::reduced_bicubic, n, 100000);
  time_feasible<2>(WeightScheme::bicubic, 30, 100000);
  time_feasible<2>(WeightScheme::bilinear, 8, 100000);
  time_feasible<3>(WeightScheme::reduced_bicubic, 150, 2000);
  for (const unsigned int n : {20u, 30u, 40u})
    agreement<2>(WeightScheme::reduced_bicubic, n, 10000);
  for (const unsigned int n : {6u, 8u})
    agreement<2>(WeightScheme::bilinear, n, 10000);
  agreement<3>(WeightScheme::reduced_bicubic, 150, 500);
  return 0;
}

#pragma once

#include <memory>
#include <strata/scenes/benchmark.h>

namespace strata::Scenes
{
  /** SolCx: a viscosity jump (at x = 1/2 unless set otherwise), density
   * sin(pi z) cos(pi x). */
  std::unique_ptr<Benchmark<2>>
  make_solcx(const BenchmarkParameters &parameters);

  /** SolKz: viscosity exp(2 B z), density -sin(2 z) cos(3 pi x). */
  std::unique_ptr<Benchmark<2>>
  make_solkz(const BenchmarkParameters &parameters);

  /** The manufactured free-slip solution with smooth variable viscosity. */
  template <int dim>
  std::unique_ptr<Benchmark<dim>>
  make_manufactured(const BenchmarkParameters &parameters);
} // namespace strata::Scenes

// Pointwise building blocks without a mesh: viscosity averaging, the small
// dense solver, and the manufactured solution's body force.

#include "check.h"

#include <cmath>
#include <complex>
#include <strata/core/dense_solve.h>
#include <strata/rheology/averaging.h>
#include <strata/scenes/manufactured_solution.h>

using namespace strata;
using namespace strata::test;

namespace
{
  /** Central-difference check of f = -div(2 eta eps(u)) + grad p. */
  template <int dim>
  double
  manufactured_residual()
  {
    const Scenes::ManufacturedSolution<dim> s(100.);
    const double                            h     = 1e-4;
    double                                  worst = 0, scale = 0;
    dealii::Point<dim>                      p;
    for (unsigned int d = 0; d < dim; ++d)
      p[d] = 0.23 + 0.17 * d;

    // tau_ij = eta (du_i/dx_j + du_j/dx_i), from the exact gradient.
    const auto tau = [&](const dealii::Point<dim> &x, unsigned int i, unsigned int j)
    {
      const auto g = s.velocity_gradient(x);
      return s.viscosity(x) * (g[i][j] + g[j][i]);
    };
    const auto f = s.body_force(p);
    for (unsigned int i = 0; i < dim; ++i)
    {
      double div_tau = 0;
      for (unsigned int j = 0; j < dim; ++j)
      {
        dealii::Point<dim> a = p, b = p;
        a[j] += h;
        b[j] -= h;
        div_tau += (tau(a, i, j) - tau(b, i, j)) / (2 * h);
      }
      dealii::Point<dim> a = p, b = p;
      a[i] += h;
      b[i] -= h;
      const double dp = (s.pressure(a) - s.pressure(b)) / (2 * h);
      worst           = std::max(worst, std::abs(div_tau - dp + f[i]));
      scale           = std::max(scale, std::abs(f[i]));
    }
    // Exact gradient against differences of the velocity.
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
      {
        dealii::Point<dim> a = p, b = p;
        a[j] += h;
        b[j] -= h;
        const double fd = (s.velocity(a)[i] - s.velocity(b)[i]) / (2 * h);
        worst           = std::max(worst, std::abs(fd - s.velocity_gradient(p)[i][j]));
      }
    double div = 0;
    for (unsigned int d = 0; d < dim; ++d)
      div += s.velocity_gradient(p)[d][d];
    return std::max(worst / scale, std::abs(div));
  }
} // namespace

int
main()
{
  using Rheology::Averaging;
  const std::vector<double> w{1., 3.}, v{1., 100.};
  check_near("arithmetic mean", Rheology::weighted_mean(Averaging::arithmetic, w, v), 75.25, 1e-12);
  check_near("harmonic mean",
             Rheology::weighted_mean(Averaging::harmonic, w, v),
             4. / (1. + 0.03),
             1e-12);
  check_near("geometric mean",
             Rheology::weighted_mean(Averaging::geometric, w, v),
             std::pow(100., 0.75),
             1e-10);
  std::vector<double> values = v;
  Rheology::average_in_place(Averaging::none, w, values);
  check_near("no averaging keeps values", values[1], 100., 0);

  // A law with memory averaged over two points (doc/rheology.md): the
  // averaged law must reproduce the series model under harmonic averaging
  // (one stress tau, strain rates adding up: <D> = <(tau - S) / 2 eta>) and
  // the parallel model under arithmetic averaging (one strain rate D,
  // stresses adding up: <tau> = <2 eta D + S>).
  {
    using T = dealii::SymmetricTensor<2, 2>;
    T S1, S2, D;
    S1[0][1] = 0.3, S1[0][0] = 0.1, S2[0][1] = -2., S2[1][1] = 0.5;
    D[0][1] = 0.7, D[0][0] = -0.2, D[1][1] = 0.2;
    const std::vector<double> eta{1., 50.};
    {
      std::vector<double> e = eta;
      std::vector<T>      S{S1, S2};
      Rheology::average_law_in_place<2>(Averaging::harmonic, w, e, S);
      // The series stress for the mean strain rate D:
      // D = sum w (tau - S_q) / (2 eta_q) / sum w.
      const double a   = (w[0] / eta[0] + w[1] / eta[1]) / (2 * (w[0] + w[1]));
      const T      b   = (w[0] / (2 * eta[0]) * S1 + w[1] / (2 * eta[1]) * S2) / (w[0] + w[1]);
      const T      tau = (D + b) / a;
      check_near("harmonic law: series stress", (2 * e[1] * D + S[1] - tau).norm(), 0, 1e-12);
      check_near("harmonic law: one law for the cell", (S[0] - S[1]).norm() + e[0] - e[1], 0, 0);
    }
    {
      std::vector<double> e = eta;
      std::vector<T>      S{S1, S2};
      Rheology::average_law_in_place<2>(Averaging::arithmetic, w, e, S);
      const T tau = (w[0] * (2 * eta[0] * D + S1) + w[1] * (2 * eta[1] * D + S2)) / (w[0] + w[1]);
      check_near("arithmetic law: parallel stress", (2 * e[0] * D + S[0] - tau).norm(), 0, 1e-12);
    }
    {
      // One material state (S / eta the same everywhere): every kind of
      // averaging keeps tau = 2 eta_K (D + S / eta).
      std::vector<double> e = eta;
      std::vector<T>      S{eta[0] * S1, eta[1] * S1};
      Rheology::average_law_in_place<2>(Averaging::geometric, w, e, S);
      check_near("geometric law: uniform S / eta kept", (S[0] / e[0] - S1).norm(), 0, 1e-12);
      std::vector<double> none = eta;
      std::vector<T>      kept{S1, S2};
      Rheology::average_law_in_place<2>(Averaging::none, w, none, kept);
      check_near("no averaging keeps the law", (kept[1] - S2).norm() + none[1] - eta[1], 0, 0);
    }
  }

  const auto x = Core::solve_dense<double>({{0, 2, 1}, {1, 1, 0}, {3, 0, 1}}, {5, 3, 4});
  check_near("dense solve x0", x[0], 1, 1e-14);
  check_near("dense solve x1", x[1], 2, 1e-14);
  check_near("dense solve x2", x[2], 1, 1e-14);
  using C      = std::complex<double>;
  const auto z = Core::solve_dense<C>({{C(0, 1), C(1)}, {C(1), C(0, 1)}}, {C(1, 1), C(1, 1)});
  check_near("complex dense solve", std::abs(z[0] - C(1)) + std::abs(z[1] - C(1)), 0, 1e-14);

  check_near("manufactured 2D: force balances the flow", manufactured_residual<2>(), 0, 1e-6);
  check_near("manufactured 3D: force balances the flow", manufactured_residual<3>(), 0, 1e-6);
  return summary();
}

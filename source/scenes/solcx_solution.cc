#include <cmath>
#include <strata/core/dense_solve.h>
#include <strata/scenes/solcx_solution.h>
#include <vector>

namespace strata::Scenes
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;

    /** Coefficients of (a, b, c, d) in the n-th derivative of the
     * homogeneous part at offset s from the jump. */
    std::array<double, 4>
    homogeneous_row(const double s, const unsigned int n)
    {
      const double ep = std::exp(pi * s), em = std::exp(-pi * s);
      const double pn = std::pow(pi, n), mn = std::pow(-pi, n);
      const double pn1 = n > 0 ? std::pow(pi, n - 1.) : 0.;
      const double mn1 = n > 0 ? std::pow(-pi, n - 1.) : 0.;
      return {{pn * ep, (n * pn1 + pn * s) * ep, mn * em, (n * mn1 + mn * s) * em}};
    }

    /** n-th derivative of the particular part sin(pi x) / (4 pi^3 eta). */
    double
    particular(const double x, const unsigned int n, const double eta)
    {
      return std::pow(pi, n) * std::sin(pi * x + n * pi / 2.) / (4. * pi * pi * pi * eta);
    }
  } // namespace

  SolCxSolution::SolCxSolution(const double eta_left, const double eta_right, const double x_jump)
      : eta{eta_left, eta_right}
      , x_jump(x_jump)
  {
    std::vector<std::vector<double>> A;
    std::vector<double>              b;

    // sum_k w_k Psi_side^(n_k)(x): one linear condition on the coefficients.
    struct Term
    {
      unsigned int side, n;
      double       weight;
    };
    const auto add_condition = [&](const double x, const std::vector<Term> &terms)
    {
      std::vector<double> row(8, 0.);
      double              rhs = 0;
      for (const auto &t : terms)
      {
        const auto h = homogeneous_row(x - x_jump, t.n);
        for (unsigned int k = 0; k < 4; ++k)
          row[4 * t.side + k] += t.weight * h[k];
        rhs -= t.weight * particular(x, t.n, eta[t.side]);
      }
      A.push_back(row);
      b.push_back(rhs);
    };

    const double eL = eta[0], eR = eta[1];
    add_condition(0., {{0, 0, 1.}});
    add_condition(0., {{0, 2, 1.}});
    add_condition(1., {{1, 0, 1.}});
    add_condition(1., {{1, 2, 1.}});
    add_condition(x_jump, {{0, 0, 1.}, {1, 0, -1.}});
    add_condition(x_jump, {{0, 1, 1.}, {1, 1, -1.}});
    // Shear traction eta (Psi'' + pi^2 Psi).
    add_condition(x_jump, {{0, 2, eL}, {0, 0, eL * pi * pi}, {1, 2, -eR}, {1, 0, -eR * pi * pi}});
    // Normal traction -p + 2 eta u_x: eta (-Psi'''/pi + 3 pi Psi') + const.
    add_condition(x_jump,
                  {{0, 3, -eL / pi}, {0, 1, 3. * pi * eL}, {1, 3, eR / pi}, {1, 1, -3. * pi * eR}});

    const auto x = Core::solve_dense(A, b);
    for (unsigned int k = 0; k < 8; ++k)
      coefficients[k] = x[k];
  }

  double
  SolCxSolution::viscosity(const double x) const
  {
    return x < x_jump ? eta[0] : eta[1];
  }

  double
  SolCxSolution::density(const double x, const double z)
  {
    return std::sin(pi * z) * std::cos(pi * x);
  }

  double
  SolCxSolution::Psi(const double x, const unsigned int n) const
  {
    const unsigned int side = x < x_jump ? 0 : 1;
    const auto         h    = homogeneous_row(x - x_jump, n);
    double             v    = particular(x, n, eta[side]);
    for (unsigned int k = 0; k < 4; ++k)
      v += coefficients[4 * side + k] * h[k];
    return v;
  }

  std::array<double, 2>
  SolCxSolution::velocity(const double x, const double z) const
  {
    return {{pi * Psi(x, 0) * std::cos(pi * z), -Psi(x, 1) * std::sin(pi * z)}};
  }

  double
  SolCxSolution::pressure(const double x, const double z) const
  {
    const double e = viscosity(x);
    return (e * (Psi(x, 3) - pi * pi * Psi(x, 1)) + std::cos(pi * x)) / pi * std::cos(pi * z);
  }
} // namespace strata::Scenes

#include <strata/swarm/weight_fitting.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace strata::Swarm
{
  namespace
  {
    /**
     * Solve the symmetric positive semi-definite system G y = r (n x n,
     * row-major) by Cholesky; false if G is singular to working precision.
     */
    bool
    cholesky_solve(std::vector<double> &G, std::vector<double> &r, const unsigned int n)
    {
      double scale = 0;
      for (unsigned int i = 0; i < n; ++i)
        scale = std::max(scale, G[i * n + i]);
      for (unsigned int j = 0; j < n; ++j)
        {
          double d = G[j * n + j];
          for (unsigned int k = 0; k < j; ++k)
            d -= G[j * n + k] * G[j * n + k];
          if (!(d > 1e-13 * scale))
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
      for (unsigned int i = 0; i < n; ++i)
        {
          double v = r[i];
          for (unsigned int k = 0; k < i; ++k)
            v -= G[i * n + k] * r[k];
          r[i] = v / G[i * n + i];
        }
      for (unsigned int i = n; i-- > 0;)
        {
          double v = r[i];
          for (unsigned int k = i + 1; k < n; ++k)
            v -= G[k * n + i] * r[k];
          r[i] = v / G[i * n + i];
        }
      return true;
    }

    /**
     * Lawson-Hanson non-negative least squares: min |A w - b|, w >= 0, with
     * A given column by column (A[p] is the column of particle p).
     */
    std::vector<double>
    nnls(const std::vector<std::vector<double>> &A, const std::vector<double> &b)
    {
      const unsigned int N = A.size(), M = b.size();
      std::vector<double> w(N, 0.), z(N);
      std::vector<bool>   passive(N, false);
      const auto residual_gradient = [&](std::vector<double> &g) {
        std::vector<double> r(b);
        for (unsigned int p = 0; p < N; ++p)
          for (unsigned int k = 0; k < M; ++k)
            r[k] -= A[p][k] * w[p];
        g.assign(N, 0.);
        for (unsigned int p = 0; p < N; ++p)
          for (unsigned int k = 0; k < M; ++k)
            g[p] += A[p][k] * r[k];
      };
      // Least squares on the passive set: normal equations (tiny systems).
      const auto solve_passive = [&](std::vector<double> &out) {
        std::vector<unsigned int> P;
        for (unsigned int p = 0; p < N; ++p)
          if (passive[p])
            P.push_back(p);
        const unsigned int  n = P.size();
        std::vector<double> G(n * n, 0.), r(n, 0.);
        for (unsigned int i = 0; i < n; ++i)
          {
            for (unsigned int j = 0; j < n; ++j)
              for (unsigned int k = 0; k < M; ++k)
                G[i * n + j] += A[P[i]][k] * A[P[j]][k];
            for (unsigned int k = 0; k < M; ++k)
              r[i] += A[P[i]][k] * b[k];
            G[i * n + i] *= 1 + 1e-12; // rank-deficient sets stay solvable
          }
        if (!cholesky_solve(G, r, n))
          return false;
        out.assign(N, 0.);
        for (unsigned int i = 0; i < n; ++i)
          out[P[i]] = r[i];
        return true;
      };

      std::vector<double> g;
      for (unsigned int iteration = 0; iteration < 3 * N + 10; ++iteration)
        {
          residual_gradient(g);
          int    best  = -1;
          double gbest = 1e-14;
          for (unsigned int p = 0; p < N; ++p)
            if (!passive[p] && g[p] > gbest)
              {
                gbest = g[p];
                best  = p;
              }
          if (best < 0)
            break;
          passive[best] = true;
          while (true)
            {
              if (!solve_passive(z))
                {
                  passive[best] = false;
                  return w;
                }
              double alpha = 1;
              bool   clean = true;
              for (unsigned int p = 0; p < N; ++p)
                if (passive[p] && z[p] <= 0)
                  {
                    clean = false;
                    alpha = std::min(alpha, w[p] / (w[p] - z[p]));
                  }
              if (clean)
                {
                  w = z;
                  break;
                }
              for (unsigned int p = 0; p < N; ++p)
                {
                  w[p] += alpha * (z[p] - w[p]);
                  if (passive[p] && w[p] <= 1e-15)
                    {
                      passive[p] = false;
                      w[p]       = 0;
                    }
                }
            }
        }
      return w;
    }
  } // namespace

  WeightScheme
  parse_weight_scheme(const std::string &name)
  {
    if (name == "fixed")
      return WeightScheme::fixed;
    if (name == "constant")
      return WeightScheme::constant;
    if (name == "quadratic")
      return WeightScheme::quadratic;
    if (name == "gauss")
      return WeightScheme::gauss;
    Assert(name == "linear", dealii::ExcMessage("unknown weight scheme " + name));
    return WeightScheme::linear;
  }

  std::string
  to_string(const WeightScheme scheme)
  {
    switch (scheme)
      {
        case WeightScheme::fixed:
          return "fixed";
        case WeightScheme::constant:
          return "constant";
        case WeightScheme::linear:
          return "linear";
        case WeightScheme::quadratic:
          return "quadratic";
        case WeightScheme::gauss:
          return "gauss";
      }
    return "";
  }

  template <int dim>
  std::vector<std::array<unsigned int, dim>>
  moment_exponents(const WeightScheme scheme)
  {
    std::vector<std::array<unsigned int, dim>> out;
    std::array<unsigned int, dim>              alpha{};
    out.push_back(alpha);
    if (scheme == WeightScheme::linear || scheme == WeightScheme::quadratic)
      for (unsigned int d = 0; d < dim; ++d)
        {
          alpha    = {};
          alpha[d] = 1;
          out.push_back(alpha);
        }
    if (scheme == WeightScheme::quadratic)
      for (unsigned int d = 0; d < dim; ++d)
        for (unsigned int e = d; e < dim; ++e)
          {
            alpha = {};
            ++alpha[d];
            ++alpha[e];
            out.push_back(alpha);
          }
    return out;
  }

  unsigned int
  required_particles(const WeightScheme scheme, const unsigned int dim)
  {
    switch (scheme)
      {
        case WeightScheme::linear:
          return dim + 1;
        case WeightScheme::quadratic:
          return (dim + 1) * (dim + 2) / 2;
        default:
          return 1;
      }
  }

  template <int dim>
  double
  monomial(const dealii::Point<dim> &x, const std::array<unsigned int, dim> &alpha)
  {
    double v = 1;
    for (unsigned int d = 0; d < dim; ++d)
      for (unsigned int k = 0; k < alpha[d]; ++k)
        v *= x[d];
    return v;
  }

  template <int dim>
  bool
  fit_weights(const std::vector<dealii::Point<dim>>            &positions,
              const std::vector<double>                        &w0,
              const std::vector<std::array<unsigned int, dim>> &exponents,
              const std::vector<double>                        &targets,
              std::vector<double>                              &weights)
  {
    const unsigned int N = positions.size(), M = exponents.size();
    AssertDimension(targets.size(), M);
    std::vector<std::vector<double>> A(N, std::vector<double>(M));
    for (unsigned int p = 0; p < N; ++p)
      for (unsigned int k = 0; k < M; ++k)
        A[p][k] = monomial<dim>(positions[p], exponents[k]);

    // Projection onto {A w = b} restricted to the free particles, fixing
    // at zero those that come out negative, until none does.
    std::vector<bool> free(N, true);
    weights = w0;
    for (unsigned int round = 0; round <= N; ++round)
      {
        unsigned int n_free = 0;
        for (unsigned int p = 0; p < N; ++p)
          n_free += free[p];
        if (n_free < M)
          break;
        std::vector<double> G(M * M, 0.), r(targets);
        for (unsigned int p = 0; p < N; ++p)
          if (free[p])
            for (unsigned int k = 0; k < M; ++k)
              {
                r[k] -= A[p][k] * w0[p];
                for (unsigned int l = 0; l < M; ++l)
                  G[k * M + l] += A[p][k] * A[p][l];
              }
        if (!cholesky_solve(G, r, M))
          break;
        bool any_negative = false;
        for (unsigned int p = 0; p < N; ++p)
          {
            if (!free[p])
              {
                weights[p] = 0;
                continue;
              }
            double w = w0[p];
            for (unsigned int k = 0; k < M; ++k)
              w += A[p][k] * r[k];
            weights[p] = w;
            any_negative |= (w < 0);
          }
        if (!any_negative)
          return true;
        for (unsigned int p = 0; p < N; ++p)
          if (free[p] && weights[p] < 0)
            free[p] = false;
      }

    // Infeasible: best moments with w >= 0, then the exact volume.
    weights    = nnls(A, targets);
    double sum = 0;
    for (const double w : weights)
      sum += w;
    if (sum > 0)
      for (double &w : weights)
        w *= targets[0] / sum;
    else
      {
        double sum0 = 0;
        for (const double w : w0)
          sum0 += w;
        for (unsigned int p = 0; p < N; ++p)
          weights[p] = w0[p] * targets[0] / sum0;
      }
    return false;
  }

  template std::vector<std::array<unsigned int, 2>>
  moment_exponents<2>(WeightScheme);
  template std::vector<std::array<unsigned int, 3>>
  moment_exponents<3>(WeightScheme);
  template double
  monomial<2>(const dealii::Point<2> &, const std::array<unsigned int, 2> &);
  template double
  monomial<3>(const dealii::Point<3> &, const std::array<unsigned int, 3> &);
  template bool
  fit_weights<2>(const std::vector<dealii::Point<2>> &,
                 const std::vector<double> &,
                 const std::vector<std::array<unsigned int, 2>> &,
                 const std::vector<double> &,
                 std::vector<double> &);
  template bool
  fit_weights<3>(const std::vector<dealii::Point<3>> &,
                 const std::vector<double> &,
                 const std::vector<std::array<unsigned int, 3>> &,
                 const std::vector<double> &,
                 std::vector<double> &);
} // namespace strata::Swarm

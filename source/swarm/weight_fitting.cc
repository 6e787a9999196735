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
    if (name == "bilinear")
      return WeightScheme::bilinear;
    if (name == "bicubic")
      return WeightScheme::bicubic;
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
        case WeightScheme::bilinear:
          return "bilinear";
        case WeightScheme::bicubic:
          return "bicubic";
      }
    return "";
  }

  template <int dim>
  std::vector<std::array<unsigned int, dim>>
  moment_exponents(const WeightScheme scheme)
  {
    std::vector<std::array<unsigned int, dim>> out;
    std::array<unsigned int, dim>              alpha{};
    if (scheme == WeightScheme::bilinear || scheme == WeightScheme::bicubic)
      {
        // Tensor-product space: every exponent up to the degree.
        const unsigned int n = scheme == WeightScheme::bilinear ? 2 : 4;
        for (unsigned int i = 0; i < std::pow(n, dim); ++i)
          {
            unsigned int index = i;
            for (unsigned int d = 0; d < dim; ++d)
              {
                alpha[d] = index % n;
                index /= n;
              }
            out.push_back(alpha);
          }
        return out;
      }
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
    return dim == 2 ? moment_exponents<2>(scheme).size() :
                      moment_exponents<3>(scheme).size();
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

    // Minimiser of |w - w0|^2 on {A_F w_F = b, w_Z = 0} for the free set F:
    // w_F = w0_F + A_F^T lambda, (A_F A_F^T) lambda = b - A_F w0_F.
    std::vector<double> lambda(M);
    const auto          project = [&](const std::vector<bool> &free,
                             std::vector<double>     &out) {
      std::vector<double> G(M * M, 0.);
      lambda = targets;
      for (unsigned int p = 0; p < N; ++p)
        if (free[p])
          for (unsigned int k = 0; k < M; ++k)
            {
              lambda[k] -= A[p][k] * w0[p];
              for (unsigned int l = 0; l < M; ++l)
                G[k * M + l] += A[p][k] * A[p][l];
            }
      if (!cholesky_solve(G, lambda, M))
        return false;
      out.assign(N, 0.);
      for (unsigned int p = 0; p < N; ++p)
        if (free[p])
          {
            out[p] = w0[p];
            for (unsigned int k = 0; k < M; ++k)
              out[p] += A[p][k] * lambda[k];
          }
      return true;
    };

    // 1. Most often the projection is already non-negative.
    std::vector<bool> free(N, true);
    if (N >= M && project(free, weights) &&
        std::all_of(weights.begin(), weights.end(), [](double v) { return v >= 0; }))
      return true;

    // 2. A feasible point: non-negative least squares on the moments.
    weights = nnls(A, targets);
    double residual = 0, scale = 0;
    for (unsigned int k = 0; k < M; ++k)
      {
        double r = targets[k];
        for (unsigned int p = 0; p < N; ++p)
          r -= A[p][k] * weights[p];
        residual += r * r;
        scale += targets[k] * targets[k];
      }
    if (residual > 1e-14 * std::max(scale, 1.))
      {
        // Infeasible: keep the best moments, with the exact volume.
        double sum = 0;
        for (const double w : weights)
          sum += w;
        double sum0 = 0;
        for (const double w : w0)
          sum0 += w;
        for (unsigned int p = 0; p < N; ++p)
          weights[p] = sum > 0 ? weights[p] * targets[0] / sum : w0[p] * targets[0] / sum0;
        return false;
      }

    // 3. Primal active-set iteration for min |w - w0|^2, A w = b, w >= 0,
    // from that feasible point (Nocedal & Wright, section 16.5).
    for (unsigned int p = 0; p < N; ++p)
      free[p] = weights[p] > 0;
    std::vector<double> target_w;
    for (unsigned int iteration = 0; iteration < 4 * N + 10; ++iteration)
      {
        if (!project(free, target_w))
          break; // degenerate free set: the feasible point is kept
        double alpha = 1, step = 0;
        int    blocking = -1;
        for (unsigned int p = 0; p < N; ++p)
          if (free[p])
            {
              const double d = target_w[p] - weights[p];
              step           = std::max(step, std::abs(d));
              if (d < 0 && -weights[p] / d < alpha)
                {
                  alpha    = -weights[p] / d;
                  blocking = p;
                }
            }
        if (step > 1e-15)
          {
            for (unsigned int p = 0; p < N; ++p)
              if (free[p])
                weights[p] += alpha * (target_w[p] - weights[p]);
            if (blocking >= 0)
              {
                weights[blocking] = 0;
                free[blocking]    = false;
              }
            continue;
          }
        // Stationary: release the bound with the most negative multiplier
        // mu_p = (w_p - w0_p) - A_p^T lambda, or stop if none is negative.
        int    release = -1;
        double most    = -1e-14;
        for (unsigned int p = 0; p < N; ++p)
          if (!free[p])
            {
              double mu = -w0[p];
              for (unsigned int k = 0; k < M; ++k)
                mu -= A[p][k] * lambda[k];
              if (mu < most)
                {
                  most    = mu;
                  release = p;
                }
            }
        if (release < 0)
          break;
        free[release] = true;
      }
    for (double &w : weights)
      w = std::max(w, 0.);
    return true;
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

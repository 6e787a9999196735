#include <algorithm>
#include <cmath>
#include <deal.II/base/exceptions.h>
#include <limits>
#include <strata/core/dense_solve.h>
#include <strata/swarm/weight_fitting.h>

namespace strata::Swarm
{
  namespace
  {
    /**
     * Lawson-Hanson non-negative least squares: min |A w - b|, w >= 0, with
     * A given column by column (A[p] is the column of particle p).
     */
    std::vector<double>
    nnls(const std::vector<std::vector<double>> &A, const std::vector<double> &b)
    {
      const unsigned int  N = A.size(), M = b.size();
      std::vector<double> w(N, 0.), z(N);
      std::vector<bool>   passive(N, false);
      const auto          residual_gradient = [&](std::vector<double> &g)
      {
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
      const auto solve_passive = [&](std::vector<double> &out)
      {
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
        if (!Core::cholesky_solve(G, r, n))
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
    if (name == "reduced-bicubic")
      return WeightScheme::reduced_bicubic;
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
      case WeightScheme::reduced_bicubic:
        return "reduced-bicubic";
    }
    return "";
  }

  namespace
  {
    /** Whether x^alpha lies in the tensor-product space Q_k. */
    template <int dim>
    bool
    in_tensor_space(const std::array<unsigned int, dim> &alpha, const unsigned int k)
    {
      return std::all_of(alpha.begin(), alpha.end(), [k](const unsigned int a) { return a <= k; });
    }

    /**
     * Whether x^alpha is needed by Q2 (doc/method.md section 3): it lies in
     * Q2, or it is x_j times (or 1 times) a monomial of d Q2 / d x_i, which
     * has degree <= 1 in x_i and <= 2 in the other directions.
     */
    template <int dim>
    bool
    needed_by_q2(const std::array<unsigned int, dim> &alpha)
    {
      if (in_tensor_space<dim>(alpha, 2))
        return true;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j <= dim; ++j) // j == dim: the factor 1
        {
          auto psi = alpha;
          if (j < dim)
          {
            if (psi[j] == 0)
              continue;
            --psi[j];
          }
          bool in_derivative = true;
          for (unsigned int d = 0; d < dim; ++d)
            in_derivative = in_derivative && psi[d] <= (d == i ? 1u : 2u);
          if (in_derivative)
            return true;
        }
      return false;
    }
  } // namespace

  template <int dim>
  std::vector<std::array<unsigned int, dim>>
  moment_exponents(const WeightScheme scheme)
  {
    std::vector<std::array<unsigned int, dim>> out;
    std::array<unsigned int, dim>              alpha{};
    if (scheme == WeightScheme::bilinear || scheme == WeightScheme::bicubic ||
        scheme == WeightScheme::reduced_bicubic)
    {
      // Tensor-product space: every exponent up to the degree (of those
      // Q2 needs, for reduced-bicubic).
      const unsigned int n = scheme == WeightScheme::bilinear ? 2 : 4;
      for (unsigned int i = 0; i < std::pow(n, dim); ++i)
      {
        unsigned int index = i;
        for (unsigned int d = 0; d < dim; ++d)
        {
          alpha[d] = index % n;
          index /= n;
        }
        if (scheme != WeightScheme::reduced_bicubic || needed_by_q2<dim>(alpha))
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
    return dim == 2 ? moment_exponents<2>(scheme).size() : moment_exponents<3>(scheme).size();
  }

  namespace
  {
    /** P_0(x), ..., P_degree(x) (Legendre) into @p values, by Bonnet's
     * recursion (j + 1) P_{j+1} = (2j + 1) x P_j - j P_{j-1}. */
    void
    legendre_values(const double x, const unsigned int degree, double *values)
    {
      values[0] = 1;
      if (degree > 0)
        values[1] = x;
      for (unsigned int j = 1; j < degree; ++j)
        values[j + 1] = ((2 * j + 1) * x * values[j] - j * values[j - 1]) / (j + 1);
    }
  } // namespace

  template <int dim>
  double
  basis_function(const dealii::Point<dim> &x, const std::array<unsigned int, dim> &alpha)
  {
    double v = 1;
    for (unsigned int d = 0; d < dim; ++d)
    {
      std::array<double, 8> values;
      Assert(alpha[d] < values.size(), dealii::ExcInternalError());
      legendre_values(x[d], alpha[d], values.data());
      v *= values[alpha[d]];
    }
    return v;
  }

  template <int dim>
  bool
  fit_weights(const std::vector<dealii::Point<dim>>            &positions,
              const std::vector<double>                        &w0,
              const std::vector<std::array<unsigned int, dim>> &exponents,
              const std::vector<double>                        &targets,
              std::vector<double>                              &weights,
              const bool                                        best_effort)
  {
    const unsigned int N = positions.size(), M = exponents.size();
    AssertDimension(targets.size(), M);
    // Scratch reused between calls (one set per thread): no allocation once
    // the largest cell has been seen.
    thread_local std::vector<double> A, At, masked, lambda, delta, r, G, L, trial, trial_w, trial_r;
    thread_local std::vector<bool>   active;
    thread_local std::vector<double> legendre;
    unsigned int                     degree = 0;
    for (const auto &alpha : exponents)
      for (const unsigned int a : alpha)
        degree = std::max(degree, a);
    // P_j(x_d) for j <= degree, then every basis function as a product of
    // dim of them (the same values as basis_function()).
    // A by particles (A[p * M + k], for the residual and the Hessian) and
    // by moments (At[k * N + p], for A^T lambda): each loop then runs over
    // contiguous, independent entries.
    legendre.resize(dim * (degree + 1));
    A.resize(N * M);
    At.resize(M * N);
    for (unsigned int p = 0; p < N; ++p)
    {
      for (unsigned int d = 0; d < dim; ++d)
        legendre_values(positions[p][d], degree, &legendre[d * (degree + 1)]);
      for (unsigned int k = 0; k < M; ++k)
      {
        double v = legendre[exponents[k][0]];
        for (unsigned int d = 1; d < dim; ++d)
          v *= legendre[d * (degree + 1) + exponents[k][d]];
        A[p * M + k]  = v;
        At[k * N + p] = v;
      }
    }
    double target_norm = 0;
    for (const double b : targets)
      target_norm += b * b;
    target_norm = std::sqrt(target_norm);

    // The minimiser of |w - w0|^2 on {A w = b, w >= 0} is
    // w = max(0, w0 + A^T lambda), where lambda minimises the convex dual
    // theta(lambda) = |max(0, w0 + A^T lambda)|^2 / 2 - b . lambda, whose
    // gradient is -(b - A w) = -r. Semismooth Newton on lambda with an
    // Armijo line search on theta (doc/method.md section 3).
    const auto evaluate = [&](const std::vector<double> &l,
                              std::vector<double>       &w,
                              std::vector<double>       &residual,
                              double                    &norm)
    {
      w.assign(w0.begin(), w0.end());
      residual     = targets;
      double theta = 0;
      for (unsigned int k = 0; k < M; ++k)
      {
        theta -= targets[k] * l[k];
        const double *column = &At[k * N];
        const double  lk     = l[k];
        for (unsigned int p = 0; p < N; ++p)
          w[p] += column[p] * lk;
      }
      for (unsigned int p = 0; p < N; ++p)
      {
        w[p] = std::max(w[p], 0.);
        if (w[p] == 0)
          continue;
        theta += 0.5 * w[p] * w[p];
        const double *a = &A[p * M];
        for (unsigned int k = 0; k < M; ++k)
          residual[k] -= a[k] * w[p];
      }
      norm = 0;
      for (const double x : residual)
        norm += x * x;
      norm = std::sqrt(norm);
      return theta;
    };
    // The generalised Hessian A_P A_P^T over the particles P with w > 0
    // (lower triangle), kept between iterations: only the particles that
    // enter or leave P change it.
    const auto update_hessian = [&](const std::vector<double> &w)
    {
      unsigned int changes = 0;
      for (unsigned int p = 0; p < N; ++p)
        changes += (w[p] > 0) != active[p];
      if (2 * changes > N)
      {
        // Most of P changed (always at the first iteration): rebuild from
        // the rows of A^T restricted to P, by dot products.
        masked.resize(M * N);
        for (unsigned int p = 0; p < N; ++p)
          active[p] = w[p] > 0;
        for (unsigned int k = 0; k < M; ++k)
          for (unsigned int p = 0; p < N; ++p)
            masked[k * N + p] = active[p] ? At[k * N + p] : 0.;
        for (unsigned int k = 0; k < M; ++k)
          for (unsigned int l = 0; l <= k; ++l)
            G[k * M + l] = Core::dot(&masked[k * N], &At[l * N], N);
        return;
      }
      for (unsigned int p = 0; p < N; ++p)
        if ((w[p] > 0) != active[p])
        {
          const double  sign = active[p] ? -1. : 1.;
          const double *a    = &A[p * M];
          for (unsigned int k = 0; k < M; ++k)
            for (unsigned int l = 0; l <= k; ++l)
              G[k * M + l] += sign * a[k] * a[l];
          active[p] = !active[p];
        }
    };

    lambda.assign(M, 0.);
    G.assign(M * M, 0.);
    active.assign(N, false);
    double residual = 0, trial_residual = 0;
    double theta = evaluate(lambda, weights, r, residual);
    for (unsigned int iteration = 0; iteration < 50 && N >= M; ++iteration)
    {
      if (residual <= 1e-13 * target_norm)
        return true;
      update_hessian(weights);
      L.resize(M * M);
      for (unsigned int k = 0; k < M; ++k)
        for (unsigned int l = 0; l <= k; ++l)
          L[k * M + l] = L[l * M + k] = G[k * M + l];
      delta = r;
      if (!Core::cholesky_solve(L, delta, M))
        break; // too few particles with positive weight
      double slope = 0;
      for (unsigned int k = 0; k < M; ++k)
        slope += delta[k] * r[k];
      double step     = 1;
      bool   improved = false;
      trial.resize(M);
      for (unsigned int halving = 0; halving < 20; ++halving, step *= 0.5)
      {
        for (unsigned int k = 0; k < M; ++k)
          trial[k] = lambda[k] + step * delta[k];
        const double trial_theta = evaluate(trial, trial_w, trial_r, trial_residual);
        if (trial_theta <= theta - 1e-4 * step * slope)
        {
          lambda.swap(trial);
          weights = trial_w;
          r.swap(trial_r);
          theta    = trial_theta;
          residual = trial_residual;
          improved = true;
          break;
        }
      }
      if (!improved)
        break;
      // An infeasible primal has an unbounded dual: theta falls without
      // limit while the residual stays.
      if (theta < -1e8 * (1 + target_norm))
        break;
    }
    if (residual <= 1e-13 * target_norm)
      return true;
    if (!best_effort)
      return false;

    // Infeasible (or Newton stalled): the best moments with w >= 0, from
    // non-negative least squares.
    std::vector<std::vector<double>> columns(N, std::vector<double>(M));
    for (unsigned int p = 0; p < N; ++p)
      for (unsigned int k = 0; k < M; ++k)
        columns[p][k] = A[p * M + k];
    weights                = nnls(columns, targets);
    double moment_residual = 0;
    for (unsigned int k = 0; k < M; ++k)
    {
      double x = targets[k];
      for (unsigned int p = 0; p < N; ++p)
        x -= A[p * M + k] * weights[p];
      moment_residual += x * x;
    }
    double sum = 0, sum0 = 0;
    for (unsigned int p = 0; p < N; ++p)
    {
      sum += weights[p];
      sum0 += w0[p];
    }
    for (unsigned int p = 0; p < N; ++p)
      weights[p] = sum > 0 ? weights[p] * targets[0] / sum : w0[p] * targets[0] / sum0;
    // Feasible after all (the Newton iteration had stalled): exact moments,
    // though not the weights closest to w0.
    return std::sqrt(moment_residual) <= 1e-9 * target_norm;
  }

  template std::vector<std::array<unsigned int, 2>> moment_exponents<2>(WeightScheme);
  template std::vector<std::array<unsigned int, 3>> moment_exponents<3>(WeightScheme);
  template double
  basis_function<2>(const dealii::Point<2> &, const std::array<unsigned int, 2> &);
  template double
  basis_function<3>(const dealii::Point<3> &, const std::array<unsigned int, 3> &);
  template bool
  fit_weights<2>(const std::vector<dealii::Point<2>> &,
                 const std::vector<double> &,
                 const std::vector<std::array<unsigned int, 2>> &,
                 const std::vector<double> &,
                 std::vector<double> &,
                 bool);
  template bool
  fit_weights<3>(const std::vector<dealii::Point<3>> &,
                 const std::vector<double> &,
                 const std::vector<std::array<unsigned int, 3>> &,
                 const std::vector<double> &,
                 std::vector<double> &,
                 bool);
} // namespace strata::Swarm

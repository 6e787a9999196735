#include <algorithm>
#include <array>
#include <cmath>
#include <strata/fe/velocity_shapes.h>

namespace strata::FE
{
  namespace
  {
    /** Whether the cell is a box with faces normal to the axes. */
    template <int dim>
    bool
    is_axis_aligned_box(const typename dealii::Triangulation<dim>::cell_iterator &cell)
    {
      const auto  &a   = cell->vertex(0);
      const auto  &b   = cell->vertex((1u << dim) - 1);
      const double tol = 1e-12 * (b - a).norm();
      for (unsigned int v = 1; v < (1u << dim) - 1; ++v)
        for (unsigned int d = 0; d < dim; ++d)
          if (std::abs(cell->vertex(v)[d] - (((v >> d) & 1) ? b[d] : a[d])) > tol)
            return false;
      return true;
    }

    /**
     * The multilinear map of a cell with vertices @p X at the unit-cell
     * point @p xi: its value @p x and Jacobian @p J (J[a][d] = dx_a/dxi_d).
     */
    template <int dim>
    void
    multilinear_map(const std::array<dealii::Point<dim>, (1u << dim)> &X,
                    const dealii::Point<dim>                          &xi,
                    dealii::Point<dim>                                &x,
                    dealii::Tensor<2, dim>                            &J)
    {
      x = dealii::Point<dim>();
      J = dealii::Tensor<2, dim>();
      for (unsigned int v = 0; v < (1u << dim); ++v)
      {
        double                 phi = 1;
        dealii::Tensor<1, dim> grad_phi;
        for (unsigned int d = 0; d < dim; ++d)
          grad_phi[d] = 1;
        for (unsigned int d = 0; d < dim; ++d)
        {
          const bool   upper = (v >> d) & 1;
          const double f     = upper ? xi[d] : 1 - xi[d];
          phi *= f;
          for (unsigned int e = 0; e < dim; ++e)
            grad_phi[e] *= (e == d) ? (upper ? 1. : -1.) : f;
        }
        for (unsigned int a = 0; a < dim; ++a)
        {
          x[a] += phi * X[v][a];
          for (unsigned int d = 0; d < dim; ++d)
            J[a][d] += X[v][a] * grad_phi[d];
        }
      }
    }
  } // namespace

  template <int dim>
  VelocityShapes<dim>::VelocityShapes(const dealii::FiniteElement<dim> &fe)
  {
    const auto &base    = fe.base_element(0);
    degree              = base.degree;
    n_s                 = base.n_dofs_per_cell();
    const auto &support = base.get_unit_support_points();

    // 1D nodes: the distinct x coordinates of the support points.
    for (const auto &p : support)
      nodes.push_back(p[0]);
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(),
                            nodes.end(),
                            [](double a, double b) { return std::abs(a - b) < 1e-12; }),
                nodes.end());
    Assert(nodes.size() == degree + 1, dealii::ExcInternalError());

    index.resize(n_s);
    for (unsigned int s = 0; s < n_s; ++s)
      for (unsigned int d = 0; d < dim; ++d)
        for (unsigned int j = 0; j < nodes.size(); ++j)
          if (std::abs(support[s][d] - nodes[j]) < 1e-12)
            index[s][d] = j;

    for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
    {
      const auto base_index = fe.system_to_base_index(i);
      if (base_index.first.first == 0)
        velocity_dofs.push_back({i, base_index.first.second, base_index.second});
    }
  }

  template <int dim>
  void
  VelocityShapes<dim>::reinit(const typename dealii::Triangulation<dim>::cell_iterator &cell,
                              const std::vector<dealii::Point<dim>>                    &reference)
  {
    n_q = reference.size();
    values.resize(n_q * n_s);
    gradients.resize(n_q * n_s);
    det_J.resize(n_q);
    positions.resize(n_q);

    constexpr unsigned int                     n_vertices = 1u << dim;
    std::array<dealii::Point<dim>, n_vertices> X;
    for (unsigned int v = 0; v < n_vertices; ++v)
      X[v] = cell->vertex(v);

    const unsigned int     n1 = nodes.size();
    std::vector<double>    L(dim * n1), dL(dim * n1);
    const bool             box = is_axis_aligned_box<dim>(cell);
    dealii::Tensor<1, dim> box_extent;
    double                 box_det = 1;
    if (box)
      for (unsigned int d = 0; d < dim; ++d)
      {
        box_extent[d] = X[n_vertices - 1][d] - X[0][d];
        box_det *= box_extent[d];
      }

    for (unsigned int q = 0; q < n_q; ++q)
    {
      const auto &xi = reference[q];
      // 1D Lagrange values and derivatives per direction.
      for (unsigned int d = 0; d < dim; ++d)
        for (unsigned int j = 0; j < n1; ++j)
        {
          double value = 1, derivative = 0;
          for (unsigned int m = 0; m < n1; ++m)
            if (m != j)
            {
              const double denominator = nodes[j] - nodes[m];
              double       product     = 1. / denominator;
              for (unsigned int n = 0; n < n1; ++n)
                if (n != j && n != m)
                  product *= (xi[d] - nodes[n]) / (nodes[j] - nodes[n]);
              derivative += product;
              value *= (xi[d] - nodes[m]) / denominator;
            }
          L[d * n1 + j]  = value;
          dL[d * n1 + j] = derivative;
        }

      if (box)
      {
        // A box: the map is x = X_0 + diag(extent) xi.
        for (unsigned int d = 0; d < dim; ++d)
          positions[q][d] = X[0][d] + box_extent[d] * xi[d];
        det_J[q] = box_det;
        for (unsigned int s = 0; s < n_s; ++s)
        {
          double                 value = 1;
          dealii::Tensor<1, dim> g;
          for (unsigned int d = 0; d < dim; ++d)
            g[d] = 1;
          for (unsigned int d = 0; d < dim; ++d)
          {
            const unsigned int j = index[s][d];
            value *= L[d * n1 + j];
            for (unsigned int e = 0; e < dim; ++e)
              g[e] *= (e == d) ? dL[d * n1 + j] : L[d * n1 + j];
          }
          for (unsigned int d = 0; d < dim; ++d)
            g[d] /= box_extent[d];
          values[q * n_s + s]    = value;
          gradients[q * n_s + s] = g;
        }
        continue;
      }

      // The multilinear geometry: x(xi) and its Jacobian.
      dealii::Tensor<2, dim> J;
      dealii::Point<dim>     x;
      multilinear_map<dim>(X, xi, x, J);
      positions[q]                        = x;
      det_J[q]                            = dealii::determinant(J);
      const dealii::Tensor<2, dim> J_invT = dealii::transpose(dealii::invert(J));

      for (unsigned int s = 0; s < n_s; ++s)
      {
        double                 value = 1;
        dealii::Tensor<1, dim> g;
        for (unsigned int d = 0; d < dim; ++d)
          g[d] = 1;
        for (unsigned int d = 0; d < dim; ++d)
        {
          const unsigned int j = index[s][d];
          value *= L[d * n1 + j];
          for (unsigned int e = 0; e < dim; ++e)
            g[e] *= (e == d) ? dL[d * n1 + j] : L[d * n1 + j];
        }
        values[q * n_s + s]    = value;
        gradients[q * n_s + s] = J_invT * g;
      }
    }
  }

  template <int dim>
  dealii::Tensor<2, dim>
  VelocityShapes<dim>::velocity_gradient(const unsigned int         q,
                                         const std::vector<double> &cell_values) const
  {
    dealii::Tensor<2, dim> g;
    for (const auto &dof : velocity_dofs)
      g[dof.component] += cell_values[dof.system_index] * gradient(dof.scalar, q);
    return g;
  }

  template class VelocityShapes<2>;
  template class VelocityShapes<3>;
} // namespace strata::FE

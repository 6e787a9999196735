// The per-cell integrals of the Stokes operator (viscous block, Newton
// tangent, body force, divergence and pressure blocks, grad-div and
// compressibility terms); the loops over cells that call them and scatter
// their results are in stokes_assembler.cc.
#include <deal.II/fe/fe_values_extractors.h>
#include <strata/core/dense_solve.h>
#include <strata/stokes/stokes_assembler.h>

namespace strata::Stokes
{
  template <int dim>
  void
  StokesAssembler<dim>::viscous_block(CellData &data) const
  {
    auto &matrix = data.matrix;
    matrix       = 0;
    add_viscous(shapes, data.point_coefficient, matrix);
    if (!data.gauss_coefficient.empty())
      add_viscous(gauss_shapes, data.gauss_coefficient, matrix);
    const auto &u_shape = shapes.dofs();
    for (unsigned int a = 0; a < u_shape.size(); ++a)
      for (unsigned int b = 0; b < a; ++b)
        matrix(u_shape[b].system_index, u_shape[a].system_index) =
          matrix(u_shape[a].system_index, u_shape[b].system_index);
  }

  template <int dim>
  void
  StokesAssembler<dim>::add_viscous(const FE::VelocityShapes<dim> &at,
                                    const std::vector<double>     &coefficient,
                                    dealii::FullMatrix<double>    &matrix) const
  {
    // A_ij = sum_q w 2 eta eps(phi_i) : eps(phi_j) with phi = psi e_c:
    // eps_i : eps_j = (delta_cd grad psi_a . grad psi_b + d_d psi_a d_c psi_b) / 2.
    const auto &u_shape = at.dofs();
    for (unsigned int q = 0; q < coefficient.size(); ++q)
    {
      const double eta_w = coefficient[q];
      for (unsigned int a = 0; a < u_shape.size(); ++a)
      {
        const auto &ia = u_shape[a];
        const auto &ga = at.gradient(ia.scalar, q);
        for (unsigned int b = 0; b <= a; ++b)
        {
          const auto &ib = u_shape[b];
          const auto &gb = at.gradient(ib.scalar, q);
          double      v  = ga[ib.component] * gb[ia.component];
          if (ia.component == ib.component)
            v += ga * gb;
          matrix(ia.system_index, ib.system_index) += eta_w * v;
        }
      }
    }
  }

  template <int dim>
  void
  StokesAssembler<dim>::newton_block(const double pressure_scaling,
                                     const bool   pressure_derivative,
                                     CellData    &data)
  {
    // tau = 2 eta(edot) eps(u), edot = |D|, D = dev eps(u): the derivative
    // along du is 2 eta eps(du) + (eta' / edot) (D : eps(du)) eps(u), so
    // N_ij = sum_q w alpha (eta' / edot) (eps(u) : eps_i)(D : eps_j). At a
    // yielding point with a memory, tau = 2 eta' (eps(u) + shift) with eta'
    // a function of |D + shift| (the memory scales with eta'): D and eps(u)
    // are shifted (G and H below). Not symmetric where div u != 0 at the
    // point (Q2-P1disc is divergence-free only weakly); its symmetric form
    // with D on both sides converged only linearly (the sinking block with
    // n = 3 stalled near 1e-6 of the first residual, against 1.2e-8 in 6
    // Newton steps with this one). Since (D : e)^2 <= 2 edot^2 e : e, the
    // block with D on both sides is positive definite if eta + alpha eta'
    // edot > 0: alpha = 1 where that holds with a margin of 10% of eta,
    // else the largest alpha that keeps the margin (a yielding point has
    // eta' edot = -eta; doc/method.md section 9). A Drucker-Prager point
    // adds the pressure's part 2 alpha (d eta / d p) (eps(u) : eps_i) psi_j
    // in the pressure columns (the unknown there is p / s, s the pressure
    // scaling), which makes the velocity-pressure block differ from B^T.
    const auto &u_shape = shapes.dofs();
    const auto &points  = data.points;
    const auto &out     = data.material_out;
    const auto &in      = data.material_in;
    auto       &trial   = data.newton_trial;
    auto       &test    = data.newton_test;
    trial.resize(u_shape.size());
    test.resize(u_shape.size());
    if (in.strain_rate.empty() || out.viscosity_derivative.empty())
      return;
    for (unsigned int q = 0; q < points.size(); ++q)
    {
      const double eta = out.viscosity[q], d_eta = out.viscosity_derivative[q];
      // The strain rate the viscosity depends on (G) and the one that
      // carries the stress change (H), shifted at yielding points with a
      // memory (MaterialOutputs::tangent_shift).
      dealii::SymmetricTensor<2, dim> G = dealii::deviator(in.strain_rate[q]);
      dealii::SymmetricTensor<2, dim> H = in.strain_rate[q];
      if (!out.tangent_shift.empty())
      {
        G += out.tangent_shift[q];
        H += out.tangent_shift[q];
      }
      const double edot    = std::sqrt(0.5 * (G * G));
      const double d_eta_p = out.viscosity_pressure_derivative.empty() || !pressure_derivative ?
                               0. :
                               out.viscosity_pressure_derivative[q];
      if ((d_eta == 0 && d_eta_p == 0) || !(edot > 0))
        continue;
      constexpr double margin = 0.1;
      double           alpha  = 1;
      if (d_eta < 0 && eta + d_eta * edot < margin * eta)
        alpha = (1 - margin) * eta / (-d_eta * edot);
      const double c   = alpha * d_eta / edot * points.JxW[q];
      const double c_p = 2 * alpha * d_eta_p * points.JxW[q];
      for (unsigned int a = 0; a < u_shape.size(); ++a)
      {
        const auto &ga = shapes.gradient(u_shape[a].scalar, q);
        double      g = 0, h = 0;
        for (unsigned int j = 0; j < dim; ++j)
        {
          g += G[u_shape[a].component][j] * ga[j];
          h += H[u_shape[a].component][j] * ga[j];
        }
        trial[a] = g; // G : eps_a
        test[a]  = h; // H : eps_a
      }
      // N x at the point, with x the current solution (pressure p / s in
      // the system's unknowns): sum_b (G : eps_b) x_b = G : eps(u), and the
      // pressure columns give c_p s (p / s).
      const double N_x = c * (G * in.strain_rate[q]) + c_p * in.pressure[q];
      for (unsigned int a = 0; a < u_shape.size(); ++a)
      {
        const unsigned int i = u_shape[a].system_index;
        for (unsigned int b = 0; b < u_shape.size(); ++b)
          data.matrix(i, u_shape[b].system_index) += c * test[a] * trial[b];
        if (c_p != 0)
          for (unsigned int k = 0; k < pressure_shapes.n_dofs(); ++k)
            data.matrix(i, pressure_shapes.system_index(k)) +=
              c_p * pressure_scaling * test[a] * pressure_shapes.value(k, q);
        // The right-hand side F + N x.
        data.rhs(i) += test[a] * N_x;
      }
    }
  }

  template <int dim>
  void
  StokesAssembler<dim>::body_force(const AssemblyInputs<dim> &in, CellData &data)
  {
    const auto        &points      = data.points;
    const auto        &out         = data.material_out;
    const bool         with_stress = !out.stress_memory.empty();
    constexpr auto     n_stress    = dealii::SymmetricTensor<2, dim>::n_independent_components;
    const unsigned int n_c         = dim + (with_stress ? n_stress : 0);
    auto              &field       = data.point_field;
    field.resize(points.size() * n_c);
    for (unsigned int q = 0; q < points.size(); ++q)
    {
      dealii::Tensor<1, dim> force = out.density[q] * in.gravity;
      if (in.temperature)
        force -= in.buoyancy.reference_density * in.buoyancy.expansion *
                 (data.material_in.temperature[q] - in.buoyancy.reference_temperature) * in.gravity;
      if (!out.additional_force.empty())
        force += out.additional_force[q];
      double *f = &field[q * n_c];
      for (unsigned int d = 0; d < dim; ++d)
        f[d] = force[d];
      if (with_stress)
        for (unsigned int k = 0; k < n_stress; ++k)
          f[dim + k] = out.stress_memory[q].access_raw_entry(k);
    }
    data.rhs = 0;
    if (data.split_ready)
    {
      data.split.split_field(n_c, field, data.gauss_field);
      add_force(gauss_shapes, data.gauss_field, with_stress, data.gauss_weights, data.rhs);
    }
    add_force(shapes, field, with_stress, points.JxW, data.rhs);
  }

  template <int dim>
  void
  StokesAssembler<dim>::add_force(const FE::VelocityShapes<dim> &at,
                                  const std::vector<double>     &field,
                                  const bool                     with_stress,
                                  const std::vector<double>     &weights,
                                  dealii::Vector<double>        &rhs) const
  {
    constexpr auto     n_stress = dealii::SymmetricTensor<2, dim>::n_independent_components;
    const unsigned int n_c      = dim + (with_stress ? n_stress : 0);
    const auto        &u_shape  = at.dofs();
    dealii::SymmetricTensor<2, dim> S;
    for (unsigned int q = 0; q < weights.size(); ++q)
    {
      const double *f = &field[q * n_c];
      if (with_stress)
        for (unsigned int k = 0; k < n_stress; ++k)
          S.access_raw_entry(k) = f[dim + k];
      // In this order of the operations: a census whose borderline fits
      // depend on round-off (doc/method.md section 3.3) stays the same as
      // before the split was added.
      for (const auto &ia : u_shape)
      {
        rhs(ia.system_index) += weights[q] * f[ia.component] * at.value(ia.scalar, q);
        if (with_stress)
        {
          // - S : eps(phi) = - sum_j S_cj d_j psi.
          const auto &ga    = at.gradient(ia.scalar, q);
          double      s_eps = 0;
          for (unsigned int j = 0; j < dim; ++j)
            s_eps += S[ia.component][j] * ga[j];
          rhs(ia.system_index) -= weights[q] * s_eps;
        }
      }
    }
  }

  template <int dim>
  void
  StokesAssembler<dim>::geometric_blocks(
    const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
    const double                                                  pressure_scaling,
    CellData                                                     &data)
  {
    const dealii::FEValuesExtractors::Vector velocities(0);
    const dealii::FEValuesExtractors::Scalar pressure(dim);
    const double                             s      = pressure_scaling;
    auto                                    &values = *gauss_values_storage;
    values.reinit(cell);
    data.mass            = 0;
    data.compressibility = 0;
    for (unsigned int q = 0; q < gauss.size(); ++q)
    {
      const double w = values.JxW(q);
      for (unsigned int a = 0; a < p_dofs.size(); ++a)
      {
        const double psi_a = values[pressure].value(p_dofs[a], q);
        for (const unsigned int j : u_dofs)
        {
          const double b = -s * psi_a * values[velocities].divergence(j, q) * w;
          data.matrix(p_dofs[a], j) += b;
          data.matrix(j, p_dofs[a]) += b;
        }
        for (unsigned int c = 0; c < p_dofs.size(); ++c)
        {
          const double m = s * s * psi_a * values[pressure].value(p_dofs[c], q) * w;
          data.mass(a, c) += m / data.eta_cell;
          data.compressibility(a, c) += m * data.inverse_bulk;
        }
      }
    }
  }

  template <int dim>
  void
  StokesAssembler<dim>::augment(const double gamma, CellData &data) const
  {
    // Cell by cell because the pressure is discontinuous. The solution is
    // unchanged (B u = g); the Schur complement becomes better conditioned.
    dealii::FullMatrix<double> W_inverse(data.mass);
    W_inverse.gauss_jordan();
    auto &matrix = data.matrix;
    for (const unsigned int i : u_dofs)
      for (const unsigned int j : u_dofs)
      {
        double sum = 0;
        for (unsigned int a = 0; a < p_dofs.size(); ++a)
          for (unsigned int c = 0; c < p_dofs.size(); ++c)
            sum += matrix(p_dofs[a], i) * W_inverse(a, c) * matrix(p_dofs[c], j);
        matrix(i, j) += gamma * sum;
      }
  }

  template <int dim>
  bool
  StokesAssembler<dim>::cell_schur_complement(CellData &data) const
  {
    // S_K = B_K A_K^+ B_K^T. A_K is singular along the rigid motions of
    // the cell, which B_K maps to zero (they are divergence-free), so the
    // columns of B_K^T lie in its range and A_K + delta I, delta a
    // relative 1e-10 of its mean diagonal, gives their solutions to about
    // that relative accuracy, with nothing along the rigid motions.
    const unsigned int nu = u_dofs.size(), np = p_dofs.size();
    auto              &G = data.schur_factor;
    auto              &r = data.schur_column;
    G.resize(nu * nu);
    r.resize(nu);
    double trace = 0;
    for (unsigned int i = 0; i < nu; ++i)
    {
      for (unsigned int j = 0; j <= i; ++j)
        G[i * nu + j] = data.matrix(u_dofs[i], u_dofs[j]);
      trace += G[i * nu + i];
    }
    const double delta = 1e-10 * trace / nu;
    for (unsigned int i = 0; i < nu; ++i)
      G[i * nu + i] += delta;
    if (!Core::cholesky_factor(G, nu, 0.))
      return false; // not positive definite: keep the 1/eta mass matrix
    for (unsigned int a = 0; a < np; ++a)
    {
      for (unsigned int i = 0; i < nu; ++i)
        r[i] = data.matrix(u_dofs[i], p_dofs[a]);
      Core::cholesky_substitute(G, r.data(), nu);
      for (unsigned int c = 0; c <= a; ++c)
      {
        double sum = 0;
        for (unsigned int i = 0; i < nu; ++i)
          sum += data.matrix(p_dofs[c], u_dofs[i]) * r[i];
        data.mass(c, a) = sum;
        data.mass(a, c) = sum;
      }
    }
    if (data.inverse_bulk > 0)
      for (unsigned int a = 0; a < np; ++a)
        for (unsigned int c = 0; c < np; ++c)
          data.mass(a, c) += data.compressibility(a, c);
    return true;
  }

  template <int dim>
  void
  StokesAssembler<dim>::add_compressibility(CellData &data) const
  {
    // The pressure block -C, and S ~ B A^-1 B^T + C.
    for (unsigned int a = 0; a < p_dofs.size(); ++a)
      for (unsigned int c = 0; c < p_dofs.size(); ++c)
      {
        data.matrix(p_dofs[a], p_dofs[c]) -= data.compressibility(a, c);
        data.mass(a, c) += data.compressibility(a, c);
      }
  }

  // The members defined here, instantiated one by one (the class itself is
  // instantiated in stokes_assembler.cc).
#define STRATA_INSTANTIATE(D)                                                          \
  template void StokesAssembler<D>::viscous_block(CellData &) const;                   \
  template void StokesAssembler<D>::add_viscous(const FE::VelocityShapes<D> &,         \
                                                const std::vector<double> &,           \
                                                dealii::FullMatrix<double> &) const;   \
  template void StokesAssembler<D>::newton_block(double, bool, CellData &);            \
  template void StokesAssembler<D>::body_force(const AssemblyInputs<D> &, CellData &); \
  template void StokesAssembler<D>::add_force(const FE::VelocityShapes<D> &,           \
                                              const std::vector<double> &,             \
                                              bool,                                    \
                                              const std::vector<double> &,             \
                                              dealii::Vector<double> &) const;         \
  template void StokesAssembler<D>::geometric_blocks(                                  \
    const typename dealii::DoFHandler<D>::active_cell_iterator &,                      \
    double,                                                                            \
    CellData &);                                                                       \
  template void StokesAssembler<D>::augment(double, CellData &) const;                 \
  template void StokesAssembler<D>::add_compressibility(CellData &) const;             \
  template bool StokesAssembler<D>::cell_schur_complement(CellData &) const;

  STRATA_INSTANTIATE(2)
  STRATA_INSTANTIATE(3)
#undef STRATA_INSTANTIATE
} // namespace strata::Stokes

// TemperatureSolver::heat_flow: the heat fluxes through the fixed faces
// from the residual of the discrete heat equation, the Nusselt number, the
// corner gradients and the temperature range (doc/method.md section 7).
#include <algorithm>
#include <cmath>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <limits>
#include <map>
#include <strata/core/banded_solve.h>
#include <strata/energy/cell_velocity.h>
#include <strata/energy/temperature_solver.h>
#include <strata/energy/time_weights.h>
#include <vector>

namespace strata::Energy
{
  using internal::cell_supg_tau;
  using internal::CellVelocity;
  using internal::residual_values;

  namespace
  {
    /**
     * 2D: -dT/dy at the two ends (smallest and largest x) of the fixed face
     * @p id, y = const, from the face's consistent flux: the function g of
     * the face's trace space with int g phi_i = s R_i / kappa for the
     * face's nodes, R_i = int kappa dT/dn phi_i the residual of the heat
     * equation there, s = -1 at the top (n = +y) and +1 at the bottom
     * (doc/method.md section 7). The face's mass matrix, banded in the
     * order of x, is gathered on every rank and solved there.
     */
    template <int dim>
    std::pair<double, double>
    consistent_end_gradients(const dealii::DoFHandler<dim>               &dofs,
                             const dealii::Mapping<dim>                  &mapping,
                             const dealii::TrilinosWrappers::MPI::Vector &residual,
                             const dealii::IndexSet                      &owned,
                             const unsigned int                           id,
                             const double                                 sign_over_kappa,
                             const MPI_Comm                               comm)
    {
      const auto                                  &fe = dofs.get_fe();
      const dealii::QGauss<dim - 1>                q(fe.degree + 1);
      dealii::FEFaceValues<dim>                    face(mapping,
                                     fe,
                                     q,
                                     dealii::update_values | dealii::update_JxW_values);
      std::vector<dealii::types::global_dof_index> local(fe.n_dofs_per_cell());
      // (i, j, M_ij) of each cell's face, (i, x_i) of its nodes, (i, R_i)
      // of the owned ones.
      std::vector<double> entries, nodes, sums;
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f : cell->face_indices())
            if (cell->at_boundary(f) && cell->face(f)->boundary_id() == id)
            {
              face.reinit(cell, f);
              cell->get_dof_indices(local);
              std::vector<unsigned int> on_face;
              for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                if (fe.has_support_on_face(i, f))
                  on_face.push_back(i);
              for (const unsigned int a : on_face)
              {
                for (const unsigned int b : on_face)
                {
                  double m = 0;
                  for (unsigned int k = 0; k < q.size(); ++k)
                    m += face.shape_value(a, k) * face.shape_value(b, k) * face.JxW(k);
                  entries.insert(entries.end(), {double(local[a]), double(local[b]), m});
                }
                const auto x =
                  mapping.transform_unit_to_real_cell(cell, fe.get_unit_support_points()[a]);
                nodes.insert(nodes.end(), {double(local[a]), x[0]});
                if (owned.is_element(local[a]))
                  sums.insert(sums.end(), {double(local[a]), residual(local[a])});
              }
            }
      std::map<dealii::types::global_dof_index, double> x_of;
      for (const auto &part : dealii::Utilities::MPI::all_gather(comm, nodes))
        for (std::size_t k = 0; k < part.size(); k += 2)
          x_of.emplace(static_cast<dealii::types::global_dof_index>(part[k]), part[k + 1]);
      std::vector<std::pair<double, dealii::types::global_dof_index>> by_x;
      for (const auto &[i, x] : x_of)
        by_x.emplace_back(x, i);
      std::sort(by_x.begin(), by_x.end());
      std::map<dealii::types::global_dof_index, std::size_t> row;
      for (const auto &[x, i] : by_x)
        row.emplace(i, row.size());
      const std::size_t                n = row.size(), w = fe.degree;
      std::vector<std::vector<double>> band(n, std::vector<double>(2 * w + 1, 0.));
      std::vector<double>              rhs(n, 0.);
      for (const auto &part : dealii::Utilities::MPI::all_gather(comm, entries))
        for (std::size_t k = 0; k < part.size(); k += 3)
        {
          const std::size_t i = row.at(static_cast<dealii::types::global_dof_index>(part[k]));
          const std::size_t j = row.at(static_cast<dealii::types::global_dof_index>(part[k + 1]));
          band[i][j + w - i] += part[k + 2];
        }
      // Each owned node once per cell that listed it: the same value.
      for (const auto &part : dealii::Utilities::MPI::all_gather(comm, sums))
        for (std::size_t k = 0; k < part.size(); k += 2)
          rhs[row.at(static_cast<dealii::types::global_dof_index>(part[k]))] =
            sign_over_kappa * part[k + 1];
      if (n == 0)
        return {0., 0.};
      const auto g = Core::solve_banded_spd(band, rhs, w);
      return {g.front(), g.back()};
    }
  } // namespace

  template <int dim>
  HeatFlow
  TemperatureSolver<dim>::heat_flow(
    const dealii::DoFHandler<dim>                    &stokes_dofs,
    const dealii::TrilinosWrappers::MPI::BlockVector &stokes_solution) const
  {
    const unsigned int            k    = fe.degree;
    const bool                    supg = parameters.stabilization == Stabilization::supg;
    const dealii::QGauss<dim>     quadrature(k + 1);
    dealii::FEValues<dim>         values = residual_values(mapping, fe, quadrature, supg);
    CellVelocity<dim>             flow(mapping, stokes_dofs, quadrature, mesh_velocity);
    const dealii::QGauss<dim - 1> face_quadrature(k + 1);
    dealii::FEFaceValues<dim>     face_values(mapping,
                                          fe,
                                          face_quadrature,
                                          dealii::update_values | dealii::update_JxW_values);
    const unsigned int            n = fe.n_dofs_per_cell(), n_q = quadrature.size();
    std::vector<dealii::types::global_dof_index> local_dofs(n);
    std::vector<dealii::Tensor<1, dim>>          grad(n_q);
    std::vector<double>                          T(n_q), T_old(n_q), T_older(n_q), laplacian(n_q),
      T_face(face_quadrature.size());
    const TimeWeights weights =
      TimeWeights::of(parameters.time_scheme, parameters.theta, last_dt, previous_dt);
    const bool             entropy = parameters.stabilization == Stabilization::entropy_viscosity;
    dealii::Vector<double> local(n);

    // Residual of the heat equation with the current temperature: at the
    // nodes of a fixed face it is the boundary flux int kappa dT/dn phi_i.
    dealii::TrilinosWrappers::MPI::Vector residual(owned, comm);
    const unsigned int                    n_faces = 2 * dim;
    std::vector<double> sums(3 + 2 * n_faces, 0.); // int T, volume, -, face T, face area
    double              t_min = std::numeric_limits<double>::max(), t_max = -t_min;
    for (const auto &cell : dofs.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      values.reinit(cell);
      const auto &u = flow.at(cell, stokes_solution);
      values.get_function_values(ghosted, T);
      values.get_function_values(old_ghosted, T_old);
      values.get_function_values(older_ghosted, T_older);
      values.get_function_gradients(ghosted, grad);
      if (supg)
        values.get_function_laplacians(ghosted, laplacian);
      // The diffusion the step solved with: kappa and the artificial one.
      const double diffusion =
        parameters.diffusivity + (entropy ? artificial_viscosity(cell_index(cell)) : 0.);
      const double tau = supg ? cell_supg_tau(cell, u, parameters.diffusivity, k) : 0.;
      local            = 0;
      for (unsigned int q = 0; q < n_q; ++q)
      {
        const double w = values.JxW(q);
        const double dTdt =
          last_dt > 0 ?
            (weights.a0 * T[q] + weights.a1 * T_old[q] + weights.a2 * T_older[q]) / last_dt :
            0.;
        const double r = dTdt + u[q] * grad[q] - parameters.internal_heating;
        // The SUPG rows too: summed over all nodes they cancel (the test
        // functions sum to one), so with them the fluxes through the faces
        // balance the heat budget exactly.
        const double strong = supg ? r - parameters.diffusivity * laplacian[q] : 0.;
        for (unsigned int i = 0; i < n; ++i)
          local(i) +=
            w * ((r * values.shape_value(i, q)) + diffusion * (grad[q] * values.shape_grad(i, q)) +
                 tau * (u[q] * values.shape_grad(i, q)) * strong);
        sums[0] += w * T[q];
        sums[1] += w;
        t_min = std::min(t_min, T[q]);
        t_max = std::max(t_max, T[q]);
      }
      cell->get_dof_indices(local_dofs);
      residual.add(local_dofs, local);
      for (const unsigned int f : cell->face_indices())
        if (cell->at_boundary(f))
        {
          const unsigned int id = cell->face(f)->boundary_id();
          face_values.reinit(cell, f);
          face_values.get_function_values(ghosted, T_face);
          for (unsigned int q = 0; q < T_face.size(); ++q)
          {
            sums[3 + 2 * id] += face_values.JxW(q) * T_face[q];
            sums[4 + 2 * id] += face_values.JxW(q);
          }
        }
    }
    residual.compress(dealii::VectorOperation::add);
    dealii::Utilities::MPI::sum(sums, comm, sums);

    HeatFlow h;
    h.mean_temperature = sums[0] / sums[1];
    h.min_temperature  = dealii::Utilities::MPI::min(t_min, comm);
    h.max_temperature  = dealii::Utilities::MPI::max(t_max, comm);
    for (const auto &[id, f] : fixed)
    {
      const dealii::IndexSet face_dofs =
        dealii::DoFTools::extract_boundary_dofs(dofs,
                                                dealii::ComponentMask(),
                                                {static_cast<dealii::types::boundary_id>(id)});
      double local_sum = 0;
      for (const auto i : face_dofs)
        if (owned.is_element(i))
          local_sum += residual(i);
      // int kappa dT/dn over the face = sum of the residual; the outward
      // heat flux is its negative.
      h.face_flux[id] = -dealii::Utilities::MPI::sum(local_sum, comm);
    }
    const unsigned int top = 2 * dim - 1, bottom = 2 * dim - 2;
    if (fixed.count(top) && fixed.count(bottom))
    {
      const double dT =
        sums[3 + 2 * bottom] / sums[4 + 2 * bottom] - sums[3 + 2 * top] / sums[4 + 2 * top];
      const double height = sums[1] / sums[4 + 2 * top];
      if (dT != 0)
        h.nusselt = h.face_flux[top] * height / (parameters.diffusivity * dT * sums[4 + 2 * top]);
    }

    if (dim == 2)
    {
      // The corners of the box and -dT/dy there, from the cell that owns
      // each corner vertex.
      dealii::Point<dim> lo, hi;
      for (unsigned int d = 0; d < dim; ++d)
      {
        lo[d] = std::numeric_limits<double>::max();
        hi[d] = -lo[d];
      }
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int v : cell->vertex_indices())
            for (unsigned int d = 0; d < dim; ++d)
            {
              lo[d] = std::min(lo[d], cell->vertex(v)[d]);
              hi[d] = std::max(hi[d], cell->vertex(v)[d]);
            }
      for (unsigned int d = 0; d < dim; ++d)
      {
        lo[d] = dealii::Utilities::MPI::min(lo[d], comm);
        hi[d] = dealii::Utilities::MPI::max(hi[d], comm);
      }
      std::vector<dealii::Point<dim>> corners(4);
      corners[0][0] = lo[0], corners[0][1] = hi[1];
      corners[1][0] = hi[0], corners[1][1] = hi[1];
      corners[2][0] = hi[0], corners[2][1] = lo[1];
      corners[3][0] = lo[0], corners[3][1] = lo[1];
      std::vector<double> g(8, 0.);
      const double        tol = 1e-10 * (hi - lo).norm();
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int v : cell->vertex_indices())
            for (unsigned int c = 0; c < 4; ++c)
              if (cell->vertex(v).distance(corners[c]) < tol && g[4 + c] == 0)
              {
                const dealii::Quadrature<dim> at_vertex(
                  dealii::GeometryInfo<dim>::unit_cell_vertex(v));
                dealii::FEValues<dim> fv(mapping, fe, at_vertex, dealii::update_gradients);
                fv.reinit(cell);
                std::vector<dealii::Tensor<1, dim>> gr(1);
                fv.get_function_gradients(ghosted, gr);
                g[c]     = -gr[0][dim - 1];
                g[4 + c] = 1;
              }
      dealii::Utilities::MPI::sum(g, comm, g);
      for (unsigned int c = 0; c < 4; ++c)
        h.corner_gradients.push_back(g[4 + c] > 0 ? g[c] / g[4 + c] : 0.);
      // On a fixed face the consistent flux replaces the point gradient:
      // top-left and top-right are the top's ends, bottom-right and
      // bottom-left the bottom's.
      const double kappa = parameters.diffusivity;
      if (fixed.count(top))
      {
        const auto [left, right] =
          consistent_end_gradients(dofs, mapping, residual, owned, top, -1. / kappa, comm);
        h.corner_gradients[0] = left;
        h.corner_gradients[1] = right;
      }
      if (fixed.count(bottom))
      {
        const auto [left, right] =
          consistent_end_gradients(dofs, mapping, residual, owned, bottom, 1. / kappa, comm);
        h.corner_gradients[2] = right;
        h.corner_gradients[3] = left;
      }
    }
    return h;
  }

  template HeatFlow
  TemperatureSolver<2>::heat_flow(const dealii::DoFHandler<2> &,
                                  const dealii::TrilinosWrappers::MPI::BlockVector &) const;
  template HeatFlow
  TemperatureSolver<3>::heat_flow(const dealii::DoFHandler<3> &,
                                  const dealii::TrilinosWrappers::MPI::BlockVector &) const;
} // namespace strata::Energy

#include <deal.II/base/array_view.h>
#include <deal.II/base/function_lib.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools_integrate_difference.h>
#include <limits>
#include <strata/postprocess/solution_norms.h>

namespace strata::Postprocess
{
  template <int dim>
  VelocityStatistics
  velocity_statistics(const FE::StokesDofs<dim>                        &dofs,
                      const dealii::Mapping<dim>                       &mapping,
                      const dealii::TrilinosWrappers::MPI::BlockVector &solution)
  {
    const dealii::QGauss<dim>                quadrature(dofs.fe().degree + 1);
    dealii::FEValues<dim>                    values(mapping,
                                 dofs.fe(),
                                 quadrature,
                                 dealii::update_values | dealii::update_JxW_values);
    const dealii::FEValuesExtractors::Vector velocities(0);
    std::vector<dealii::Tensor<1, dim>>      u(quadrature.size());

    double integral = 0, volume = 0, max_speed = 0;
    double min_time = std::numeric_limits<double>::infinity();
    for (const auto &cell : dofs.dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
      {
        values.reinit(cell);
        values[velocities].get_function_values(solution, u);
        double cell_max = 0;
        for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          integral += u[q].norm_square() * values.JxW(q);
          volume += values.JxW(q);
          cell_max = std::max(cell_max, u[q].norm());
        }
        max_speed = std::max(max_speed, cell_max);
        if (cell_max > 0)
          min_time = std::min(min_time, cell->minimum_vertex_distance() / cell_max);
      }
    const MPI_Comm     comm = dofs.dof_handler().get_communicator();
    VelocityStatistics s;
    s.vrms              = std::sqrt(dealii::Utilities::MPI::sum(integral, comm) /
                       dealii::Utilities::MPI::sum(volume, comm));
    s.max_speed         = dealii::Utilities::MPI::max(max_speed, comm);
    s.min_crossing_time = dealii::Utilities::MPI::min(min_time, comm);
    return s;
  }

  template <int dim>
  ErrorNorms
  error_norms(const FE::StokesDofs<dim>                        &dofs,
              const dealii::Mapping<dim>                       &mapping,
              const dealii::TrilinosWrappers::MPI::BlockVector &solution,
              const dealii::Function<dim>                      &exact)
  {
    const auto                                &tria = dofs.dof_handler().get_triangulation();
    const dealii::QGauss<dim>                  quadrature(FE::velocity_degree(dofs.element()) + 2);
    const dealii::ComponentSelectFunction<dim> u_mask(
      std::make_pair(0u, static_cast<unsigned int>(dim)),
      dim + 1);
    const dealii::ComponentSelectFunction<dim> p_mask(dim, dim + 1);
    dealii::Vector<float>                      cellwise(tria.n_active_cells());

    const auto norm = [&](const dealii::ComponentSelectFunction<dim> &mask,
                          const dealii::VectorTools::NormType         type)
    {
      dealii::VectorTools::integrate_difference(mapping,
                                                dofs.dof_handler(),
                                                solution,
                                                exact,
                                                cellwise,
                                                quadrature,
                                                type,
                                                &mask);
      return dealii::VectorTools::compute_global_error(tria, cellwise, type);
    };
    ErrorNorms e;
    e.u_L1 = norm(u_mask, dealii::VectorTools::L1_norm);
    e.u_L2 = norm(u_mask, dealii::VectorTools::L2_norm);
    e.p_L1 = norm(p_mask, dealii::VectorTools::L1_norm);
    e.p_L2 = norm(p_mask, dealii::VectorTools::L2_norm);
    return e;
  }


  template <int dim>
  ErrorNorms
  approximation_errors(const FE::StokesDofs<dim>   &dofs,
                       const dealii::Mapping<dim>  &mapping,
                       const dealii::Function<dim> &exact)
  {
    const auto               &fe = dofs.fe();
    const dealii::QGauss<dim> quadrature(FE::velocity_degree(dofs.element()) + 2);
    dealii::FEValues<dim>     values(mapping,
                                 fe,
                                 quadrature,
                                 dealii::update_values | dealii::update_quadrature_points |
                                   dealii::update_JxW_values);
    const unsigned int        n = fe.n_dofs_per_cell(), nq = quadrature.size();
    // The velocity DoFs (component, unit support point) and the pressure DoFs.
    std::vector<unsigned int>       u_dofs, p_dofs;
    std::vector<dealii::Point<dim>> u_points;
    for (unsigned int i = 0; i < n; ++i)
    {
      const unsigned int c = fe.system_to_component_index(i).first;
      if (c < dim)
      {
        const auto base = fe.system_to_base_index(i);
        u_dofs.push_back(i);
        u_points.push_back(fe.base_element(base.first.first).unit_support_point(base.second));
      }
      else
        p_dofs.push_back(i);
    }
    const unsigned int         np = p_dofs.size();
    dealii::FullMatrix<double> mass(np, np);
    dealii::Vector<double>     rhs(np), coefficients(np);
    std::vector<double>        u_coefficients(u_dofs.size());
    dealii::Vector<double>     exact_value(dim + 1);

    double sums[4] = {0, 0, 0, 0}; // u_L1, u_L2^2, p_L1, p_L2^2
    for (const auto &cell : dofs.dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
      {
        values.reinit(cell);
        for (unsigned int k = 0; k < u_dofs.size(); ++k)
        {
          const unsigned int c = fe.system_to_component_index(u_dofs[k]).first;
          u_coefficients[k] =
            exact.value(mapping.transform_unit_to_real_cell(cell, u_points[k]), c);
        }
        mass = 0;
        rhs  = 0;
        for (unsigned int q = 0; q < nq; ++q)
        {
          const double p = exact.value(values.quadrature_point(q), dim);
          for (unsigned int a = 0; a < np; ++a)
          {
            const double phi_a = values.shape_value_component(p_dofs[a], q, dim);
            rhs(a) += phi_a * p * values.JxW(q);
            for (unsigned int b = 0; b < np; ++b)
              mass(a, b) += phi_a * values.shape_value_component(p_dofs[b], q, dim) * values.JxW(q);
          }
        }
        mass.gauss_jordan();
        mass.vmult(coefficients, rhs);
        for (unsigned int q = 0; q < nq; ++q)
        {
          exact.vector_value(values.quadrature_point(q), exact_value);
          double e_u1 = 0, e_u2 = 0;
          for (unsigned int c = 0; c < dim; ++c)
          {
            double u = 0;
            for (unsigned int k = 0; k < u_dofs.size(); ++k)
              if (fe.system_to_component_index(u_dofs[k]).first == c)
                u += u_coefficients[k] * values.shape_value_component(u_dofs[k], q, c);
            e_u1 += std::abs(u - exact_value(c));
            e_u2 += (u - exact_value(c)) * (u - exact_value(c));
          }
          double p = 0;
          for (unsigned int a = 0; a < np; ++a)
            p += coefficients(a) * values.shape_value_component(p_dofs[a], q, dim);
          const double e_p = p - exact_value(dim);
          sums[0] += e_u1 * values.JxW(q);
          sums[1] += e_u2 * values.JxW(q);
          sums[2] += std::abs(e_p) * values.JxW(q);
          sums[3] += e_p * e_p * values.JxW(q);
        }
      }
    dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(sums, 4),
                                dofs.dof_handler().get_communicator(),
                                dealii::ArrayView<double>(sums, 4));
    ErrorNorms e;
    e.u_L1 = sums[0];
    e.u_L2 = std::sqrt(sums[1]);
    e.p_L1 = sums[2];
    e.p_L2 = std::sqrt(sums[3]);
    return e;
  }

  template VelocityStatistics
  velocity_statistics<2>(const FE::StokesDofs<2> &,
                         const dealii::Mapping<2> &,
                         const dealii::TrilinosWrappers::MPI::BlockVector &);
  template VelocityStatistics
  velocity_statistics<3>(const FE::StokesDofs<3> &,
                         const dealii::Mapping<3> &,
                         const dealii::TrilinosWrappers::MPI::BlockVector &);
  template ErrorNorms
  error_norms<2>(const FE::StokesDofs<2> &,
                 const dealii::Mapping<2> &,
                 const dealii::TrilinosWrappers::MPI::BlockVector &,
                 const dealii::Function<2> &);
  template ErrorNorms
  error_norms<3>(const FE::StokesDofs<3> &,
                 const dealii::Mapping<3> &,
                 const dealii::TrilinosWrappers::MPI::BlockVector &,
                 const dealii::Function<3> &);
  template ErrorNorms
  approximation_errors<2>(const FE::StokesDofs<2> &,
                          const dealii::Mapping<2> &,
                          const dealii::Function<2> &);
  template ErrorNorms
  approximation_errors<3>(const FE::StokesDofs<3> &,
                          const dealii::Mapping<3> &,
                          const dealii::Function<3> &);
} // namespace strata::Postprocess

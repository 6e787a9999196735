#include <deal.II/base/function_lib.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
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
} // namespace strata::Postprocess

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_vector.h>
#include <strata/fe/solution_check.h>
#include <vector>

namespace strata::FE
{
  template <int dim, typename VectorType>
  NonFinite<dim>
  find_non_finite(const dealii::DoFHandler<dim> &dof_handler, const VectorType &solution)
  {
    const MPI_Comm      comm = dof_handler.get_communicator();
    const auto         &fe   = dof_handler.get_fe();
    std::vector<double> values(fe.n_dofs_per_cell());
    // found flag, component, location
    std::vector<double> local(2 + dim, 0.);
    for (const auto &cell : dof_handler.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      cell->get_dof_values(solution, values.begin(), values.end());
      for (unsigned int i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
        {
          local[0] = 1;
          local[1] = fe.system_to_component_index(i).first;
          for (unsigned int d = 0; d < dim; ++d)
            local[2 + d] = cell->center()[d];
          break;
        }
      if (local[0] != 0)
        break;
    }
    const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const unsigned int first   = dealii::Utilities::MPI::min(local[0] != 0 ? rank : n_ranks, comm);
    NonFinite<dim>     result;
    if (first == n_ranks)
      return result;
    if (rank != first)
      local.assign(local.size(), 0.);
    dealii::Utilities::MPI::sum(local, comm, local);
    result.found     = true;
    result.component = static_cast<unsigned int>(local[1]);
    for (unsigned int d = 0; d < dim; ++d)
      result.location[d] = local[2 + d];
    return result;
  }

  template NonFinite<2>
  find_non_finite<2>(const dealii::DoFHandler<2> &,
                     const dealii::TrilinosWrappers::MPI::BlockVector &);
  template NonFinite<3>
  find_non_finite<3>(const dealii::DoFHandler<3> &,
                     const dealii::TrilinosWrappers::MPI::BlockVector &);
  template NonFinite<2>
  find_non_finite<2>(const dealii::DoFHandler<2> &, const dealii::TrilinosWrappers::MPI::Vector &);
  template NonFinite<3>
  find_non_finite<3>(const dealii::DoFHandler<3> &, const dealii::TrilinosWrappers::MPI::Vector &);
} // namespace strata::FE

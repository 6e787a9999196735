#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <fstream>
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/fe/nodal_csv.h>
#include <strata/fe/node_key.h>
#include <strata/fe/velocity_boundary.h>
#include <strata/postprocess/nodal_velocity.h>

namespace strata::Postprocess
{
  namespace
  {
    /**
     * For each velocity node owned by this rank (the owner of its first
     * component's DoF), its position and velocity.
     */
    template <int dim>
    std::vector<std::pair<dealii::Point<dim>, std::array<double, dim>>>
    owned_nodes(const FE::StokesDofs<dim>                        &dofs,
                const dealii::Mapping<dim>                       &mapping,
                const dealii::TrilinosWrappers::MPI::BlockVector &solution)
    {
      const auto support = FE::velocity_support_points(dofs.dof_handler(), mapping);
      std::map<std::array<long long, dim>, std::pair<dealii::Point<dim>, std::array<double, dim>>>
                                                   nodes;
      std::map<std::array<long long, dim>, bool>   owned;
      const auto                                  &fe = dofs.fe();
      std::vector<dealii::types::global_dof_index> local(fe.n_dofs_per_cell());
      const auto &owned_dofs = dofs.dof_handler().locally_owned_dofs();
      for (const auto &cell : dofs.dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
        {
          cell->get_dof_indices(local);
          for (unsigned int i = 0; i < local.size(); ++i)
          {
            const unsigned int c = fe.system_to_component_index(i).first;
            if (c >= dim)
              continue;
            const auto k = FE::node_key(support.at(local[i]));
            auto      &n = nodes[k];
            n.first      = support.at(local[i]);
            n.second[c]  = solution(local[i]);
            if (c == 0)
              owned[k] = owned_dofs.is_element(local[i]);
          }
        }
      std::vector<std::pair<dealii::Point<dim>, std::array<double, dim>>> out;
      for (const auto &[k, n] : nodes)
        if (owned[k])
          out.push_back(n);
      return out;
    }
  } // namespace

  template <int dim>
  void
  write_nodal_velocity(const FE::StokesDofs<dim>                        &dofs,
                       const dealii::Mapping<dim>                       &mapping,
                       const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                       const std::string                                &filename)
  {
    std::vector<std::pair<dealii::Point<dim>, std::vector<double>>> rows;
    for (const auto &[x, u] : owned_nodes(dofs, mapping, solution))
      rows.emplace_back(x, std::vector<double>(u.begin(), u.end()));
    static const std::vector<std::string> names =
      dim == 2 ? std::vector<std::string>{"u", "v"} : std::vector<std::string>{"u", "v", "w"};
    FE::write_nodal_csv<dim>(filename, names, rows, dofs.dof_handler().get_communicator());
  }

  template <int dim>
  ReferenceVelocity<dim>::ReferenceVelocity(const std::string     &filename,
                                            const Core::PrmReader &reader,
                                            const std::string     &path)
      : filename(filename)
  {
    for (const auto &[key, u] :
         FE::read_nodal_csv<dim>(filename, dim, "a nodal_velocity.csv", reader, path))
      for (unsigned int d = 0; d < dim; ++d)
        velocity[key][d] = u[d];
  }

  template <int dim>
  double
  ReferenceVelocity<dim>::error(const FE::StokesDofs<dim>                        &dofs,
                                const dealii::Mapping<dim>                       &mapping,
                                const dealii::TrilinosWrappers::MPI::BlockVector &solution) const
  {
    double       difference = 0, norm = 0;
    unsigned int missing = 0;
    for (const auto &[x, u] : owned_nodes(dofs, mapping, solution))
    {
      const auto it = velocity.find(FE::node_key(x));
      if (it == velocity.end())
      {
        ++missing;
        continue;
      }
      for (unsigned int d = 0; d < dim; ++d)
      {
        difference += (it->second[d] - u[d]) * (it->second[d] - u[d]);
        norm += it->second[d] * it->second[d];
      }
    }
    const MPI_Comm comm = dofs.dof_handler().get_communicator();
    if (dealii::Utilities::MPI::sum(missing, comm) > 0)
      throw Core::RunError("the reference nodal velocity '" + filename +
                           "' lacks nodes of this mesh; it must come from a "
                           "mesh that contains every velocity node of this one");
    return std::sqrt(dealii::Utilities::MPI::sum(difference, comm) /
                     dealii::Utilities::MPI::sum(norm, comm));
  }

  template void
  write_nodal_velocity<2>(const FE::StokesDofs<2> &,
                          const dealii::Mapping<2> &,
                          const dealii::TrilinosWrappers::MPI::BlockVector &,
                          const std::string &);
  template void
  write_nodal_velocity<3>(const FE::StokesDofs<3> &,
                          const dealii::Mapping<3> &,
                          const dealii::TrilinosWrappers::MPI::BlockVector &,
                          const std::string &);
  template class ReferenceVelocity<2>;
  template class ReferenceVelocity<3>;
} // namespace strata::Postprocess

#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <strata/core/fingerprint.h>
#include <strata/fe/stokes_dofs.h>

namespace strata::FE
{
  template <int dim>
  StokesDofs<dim>::StokesDofs(const dealii::Triangulation<dim> &triangulation,
                              const StokesElement               element)
      : element_type(element)
      , fe_system(make_stokes_fe<dim>(element))
      , handler(triangulation)
  {
  }

  template <int dim>
  void
  StokesDofs<dim>::distribute()
  {
    handler.distribute_dofs(*fe_system);
    // In the order of the cells' hierarchy, not of the vertex and line
    // indices, which differ between an adapted mesh and the same mesh
    // loaded from a checkpoint: the same numbering either way.
    dealii::DoFRenumbering::hierarchical(handler);

    std::vector<unsigned int> block_component(dim + 1, 0);
    block_component[dim] = 1;
    dealii::DoFRenumbering::component_wise(handler, block_component);

    dofs_per_block = dealii::DoFTools::count_dofs_per_fe_block(handler, block_component);
    const auto n_u = dofs_per_block[0], n_p = dofs_per_block[1];

    const dealii::IndexSet &locally_owned = handler.locally_owned_dofs();
    owned = {locally_owned.get_view(0, n_u), locally_owned.get_view(n_u, n_u + n_p)};

    dealii::DoFTools::extract_locally_relevant_dofs(handler, all_relevant);
    relevant = {all_relevant.get_view(0, n_u), all_relevant.get_view(n_u, n_u + n_p)};
  }

  template <int dim>
  void
  StokesDofs<dim>::make_constraints(const VelocityBoundary<dim> &boundary,
                                    const dealii::Mapping<dim>  &mapping,
                                    const double                 time)
  {
    constraint_set.clear();
    constraint_set.reinit(all_relevant);
    dealii::DoFTools::make_hanging_node_constraints(handler, constraint_set);
    boundary.add_constraints(handler, mapping, time, constraint_set);
    constraint_set.close();

    Core::Fingerprint fingerprint;
    for (const auto &line : constraint_set.get_lines())
    {
      fingerprint.add(static_cast<std::uint64_t>(line.index));
      for (const auto &[column, weight] : line.entries)
      {
        fingerprint.add(static_cast<std::uint64_t>(column));
        fingerprint.add(weight);
      }
    }
    structure = fingerprint.value();
  }

  template class StokesDofs<2>;
  template class StokesDofs<3>;
} // namespace strata::FE

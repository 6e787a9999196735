#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <strata/stokes/pressure_null_space.h>

namespace strata::Stokes
{
  template <int dim>
  PressureNullSpace<dim>::PressureNullSpace(const FE::StokesDofs<dim>  &dofs,
                                            const dealii::Mapping<dim> &mapping)
  {
    const auto    &owned = dofs.owned_partitioning()[1];
    const MPI_Comm comm  = dofs.dof_handler().get_communicator();
    constant_mode.reinit(owned, comm);
    integrals.reinit(owned, comm);

    // FE_DGP's basis is a Legendre basis whose first function is the
    // constant 1, so the constant mode is 1 on the first pressure DoF of
    // every cell and 0 elsewhere.
    const dealii::QGauss<dim>                    quadrature(dofs.fe().degree + 1);
    dealii::FEValues<dim>                        values(mapping,
                                 dofs.fe(),
                                 quadrature,
                                 dealii::update_values | dealii::update_JxW_values);
    std::vector<dealii::types::global_dof_index> local(dofs.fe().n_dofs_per_cell());
    for (const auto &cell : dofs.dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
      {
        values.reinit(cell);
        cell->get_dof_indices(local);
        for (unsigned int i = 0; i < local.size(); ++i)
          if (dofs.fe().system_to_component_index(i).first == dim)
          {
            if (dofs.fe().system_to_component_index(i).second == 0)
              constant_mode[local[i] - dofs.n_velocity_dofs()] = 1.;
            double integral = 0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              integral += values.shape_value(i, q) * values.JxW(q);
            integrals[local[i] - dofs.n_velocity_dofs()] = integral;
          }
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          volume += values.JxW(q);
      }
    constant_mode.compress(dealii::VectorOperation::insert);
    integrals.compress(dealii::VectorOperation::insert);
    volume = dealii::Utilities::MPI::sum(volume, comm);
  }

  template <int dim>
  double
  PressureNullSpace<dim>::filter(dealii::TrilinosWrappers::MPI::Vector &v) const
  {
    const double norm_before = v.l2_norm();
    const double along       = (v * constant_mode) / constant_mode.norm_sqr();
    v.add(-along, constant_mode);
    return norm_before > 0 ? std::abs(along) * constant_mode.l2_norm() / norm_before : 0.;
  }

  template <int dim>
  double
  PressureNullSpace<dim>::mean(const dealii::TrilinosWrappers::MPI::Vector &p) const
  {
    return (p * integrals) / volume;
  }

  template <int dim>
  void
  PressureNullSpace<dim>::normalise(dealii::TrilinosWrappers::MPI::Vector &p) const
  {
    p.add(-mean(p), constant_mode);
  }

  template class PressureNullSpace<2>;
  template class PressureNullSpace<3>;
} // namespace strata::Stokes

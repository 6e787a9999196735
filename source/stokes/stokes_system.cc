#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/block_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <strata/stokes/stokes_system.h>
#include <strata/stokes/velocity_multigrid.h>

namespace strata::Stokes
{
  template <int dim>
  StokesSystem<dim>::StokesSystem() = default;

  template <int dim>
  StokesSystem<dim>::~StokesSystem()
  {
    // The preconditioner refers to the matrix: it goes first.
    velocity_amg.reset();
  }

  template <int dim>
  void
  StokesSystem<dim>::reinit(const FE::StokesDofs<dim> &dofs, MPI_Comm comm)
  {
    velocity_amg.reset();
    ++matrix_version;
    matrix.clear();
    dealii::Table<2, dealii::DoFTools::Coupling> coupling(dim + 1, dim + 1);
    // Pressure-pressure couplings exist within a cell only (the pressure
    // is discontinuous): the block of compressible materials.
    for (unsigned int c = 0; c < dim + 1; ++c)
      for (unsigned int d = 0; d < dim + 1; ++d)
        coupling[c][d] = dealii::DoFTools::always;

    dealii::BlockDynamicSparsityPattern dsp(dofs.relevant_partitioning());
    dealii::DoFTools::make_sparsity_pattern(dofs.dof_handler(),
                                            coupling,
                                            dsp,
                                            dofs.constraints(),
                                            false);
    dealii::SparsityTools::distribute_sparsity_pattern(dsp,
                                                       dofs.dof_handler().locally_owned_dofs(),
                                                       comm,
                                                       dofs.locally_relevant_dofs());
    matrix.reinit(dofs.owned_partitioning(), dsp, comm);
    rhs.reinit(dofs.owned_partitioning(), comm);
    schur_inverse.reinit(dofs.owned_partitioning()[1]);
    if (multigrid)
      multigrid->reinit(dofs);
  }

  template struct StokesSystem<2>;
  template struct StokesSystem<3>;
} // namespace strata::Stokes

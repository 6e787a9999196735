// The Simulator's mesh hooks: repartitioning and the adaptivity hook
// change_mesh(), which carry what lives on the cells to the new mesh.
#include <deal.II/distributed/solution_transfer.h>
#include <strata/simulator.h>

namespace strata
{
  template <int dim>
  void
  Simulator<dim>::repartition(const double time)
  {
    if (dealii::Utilities::MPI::n_mpi_processes(comm) > 1)
      // The coarse-mesh vertices moved with the rest, so the cells p4est
      // rebuilds are already in the moved box; a free surface writes its
      // vertices back (change_mesh()).
      change_mesh([this]() { triangulation.repartition(); }, time);
  }

  template <int dim>
  void
  Simulator<dim>::change_mesh(const std::function<void()> &change, const double time)
  {
    // What lives on the cells goes with them: particles, the temperature
    // and the Stokes solution (the next solve's initial guess).
    auto *handler = lagrangian ? &lagrangian->swarm().handler() : nullptr;
    if (handler)
      handler->prepare_for_coarsening_and_refinement();
    if (temperature)
      temperature->prepare_for_repartition();
    dealii::parallel::distributed::SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::BlockVector>
      stokes(dofs.dof_handler());
    stokes.prepare_for_coarsening_and_refinement(ghosted_solution);
    if (free_surface)
      free_surface->prepare_for_change();
    change();
    // The vertices of a free surface first: the particles find their new
    // cells in the moved geometry.
    if (free_surface)
      free_surface->finish_change();
    if (handler)
      handler->unpack_after_coarsening_and_refinement();
    if (temperature)
      temperature->finish_repartition();

    dofs.distribute();
    dofs.make_constraints(scene.boundary, mapping, time);
    system.reinit(dofs, comm);
    solution.reinit(dofs.owned_partitioning(), comm);
    stokes.interpolate(solution);
    ghosted_solution.reinit(dofs.owned_partitioning(), dofs.relevant_partitioning(), comm);
    ghosted_solution = solution;
    if (lagrangian)
      lagrangian->points().geometry_changed();
    // The cells' material fields belong to the old cells until the next
    // assembly.
    cell_fields.reinit(0);
    // Velocities of another mesh are not compared.
    last_velocity.clear();
    triangulation.signals.mesh_movement();
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace strata

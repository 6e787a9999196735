// The Simulator's adaptivity: the indicator of the scene's criteria, the
// marking, and the change of the mesh with what lives on its cells
// (doc/adaptivity.md).

#include <deal.II/base/timer.h>
#include <strata/core/named_list.h>
#include <strata/mesh/refinement_indicators.h>
#include <strata/simulator.h>

namespace strata
{
  template <int dim>
  bool
  Simulator<dim>::adaptation_due(const unsigned int step) const
  {
    const unsigned int interval = parameters.adaptivity.interval;
    return interval > 0 && step > 0 && step % interval == 0;
  }

  template <int dim>
  void
  Simulator<dim>::adapt(const double time, const bool from_layout)
  {
    dealii::Timer                      timer;
    const auto                        &prm = parameters.adaptivity;
    std::vector<dealii::Vector<float>> indicators;
    for (const auto criterion : prm.criteria)
      switch (criterion)
      {
        case Mesh::RefinementCriterion::material_interface:
          if (lagrangian && !from_layout)
          {
            auto &handler = lagrangian->swarm().handler();
            handler.exchange_ghost_particles();
            indicators.push_back(Mesh::interface_indicator<dim>(
              triangulation,
              Mesh::mixed_cells<dim>(handler, triangulation, properties.material.first)));
          }
          else
            indicators.push_back(Mesh::interface_indicator<dim>(
              triangulation,
              Mesh::mixed_cells<dim>(triangulation, scene.material_at)));
          break;
        case Mesh::RefinementCriterion::viscosity:
          // From the last assembly, on this mesh (none before the first
          // solve: the initial adaptations do without).
          if (cell_fields.viscosity_contrast.size() == triangulation.n_active_cells())
            indicators.push_back(cell_fields.viscosity_contrast);
          else
            indicators.emplace_back(triangulation.n_active_cells());
          break;
        case Mesh::RefinementCriterion::strain_rate:
          indicators.push_back(
            Mesh::strain_rate_indicator<dim>(dofs.dof_handler(), mapping, ghosted_solution));
          break;
        case Mesh::RefinementCriterion::velocity:
          indicators.push_back(
            Mesh::velocity_indicator<dim>(dofs.dof_handler(), mapping, ghosted_solution));
          break;
        case Mesh::RefinementCriterion::temperature:
          indicators.push_back(Mesh::temperature_indicator<dim>(temperature->dof_handler(),
                                                                mapping,
                                                                temperature->solution()));
          break;
      }
    const auto indicator = Mesh::combine_indicators(indicators, prm.weights, comm);

    // The refinement regions stay a floor: no cell is coarsened below the
    // level they gave the initial mesh.
    const unsigned int global = parameters.scene.box.global_refinement;
    std::function<unsigned int(const typename dealii::Triangulation<dim>::active_cell_iterator &)>
      floor_level;
    if (scene.refinement_levels)
      floor_level = [this, global](const auto &cell)
      { return Mesh::region_level<dim>(cell, global, scene.refinement_levels); };
    adaptation = Mesh::mark_cells<dim>(triangulation, indicator, prm, floor_level);

    const unsigned long long n_particles =
      lagrangian ? lagrangian->swarm().handler().n_global_particles() : 0;
    change_mesh([this]() { triangulation.execute_coarsening_and_refinement(); }, time);
    adaptation.cells_after = triangulation.n_global_active_cells();

    if (lagrangian)
    {
      // The transfer keeps every particle; the population control that
      // follows (that of the move, doc/adaptivity.md) fills sparse
      // children, thins merged cells and fits the weights.
      const unsigned long long moved = lagrangian->swarm().handler().n_global_particles();
      AssertThrow(moved == n_particles,
                  dealii::ExcMessage("the mesh adaptation at t = " + Core::format_number(time) +
                                     " changed the number of particles from " +
                                     std::to_string(n_particles) + " to " + std::to_string(moved) +
                                     " (an internal error)"));
    }
    adapt_seconds = dealii::Utilities::MPI::max(timer.wall_time(), comm);
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace strata

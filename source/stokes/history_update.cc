#include <strata/fe/point_velocity.h>
#include <strata/fe/pressure_shapes.h>
#include <strata/stokes/history_update.h>

namespace strata::Stokes
{
  namespace
  {
    /**
     * The material inputs at points of one cell: the particles of the cell,
     * or the cell's integration points, with the strain rate, spin, pressure
     * and temperature of a solution there.
     */
    template <int dim>
    class CellInputs
    {
    public:
      CellInputs(const FE::StokesDofs<dim>                        &dofs,
                 const dealii::Mapping<dim>                       &mapping,
                 const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                 const HistoryInputs<dim>                         &inputs)
          : solution(solution)
          , inputs(inputs)
          , velocity(mapping, dofs.fe())
          , pressure_shapes(dofs.fe())
          , values(dofs.fe().n_dofs_per_cell())
      {
      }

      /**
       * The particles of @p cell into @p in and @p history (writable
       * property arrays, same order); false if the cell has none.
       */
      bool
      particles(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
                Swarm::ParticleSet<dim>                                      &swarm,
                Rheology::MaterialInputs<dim>                                &in,
                std::vector<double *>                                        &history)
      {
        const auto range = swarm.handler().particles_in_cell(cell);
        if (range.begin() == range.end())
          return false;
        const auto &layout = swarm.layout();
        reference.clear();
        history.clear();
        in.position.clear();
        in.material.clear();
        for (auto p = range.begin(); p != range.end(); ++p)
        {
          reference.push_back(p->get_reference_location());
          in.position.push_back(p->get_location());
          auto props = p->get_properties();
          in.material.push_back(static_cast<unsigned int>(props[layout.material.first]));
          history.push_back(props.data());
        }
        in.history.assign(history.begin(), history.end());
        solution_at(cell, reference, in);
        return true;
      }

      /**
       * The law of the solve averaged over the integration points of
       * @p cell with the assembly's weights.
       */
      Rheology::AveragedLaw<dim>
      averaged_law(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
                   const Rheology::MaterialModel<dim>                           &model)
      {
        inputs.points->fill(cell, points);
        Rheology::MaterialInputs<dim> in;
        in.position = points.position;
        in.material = points.material;
        in.history  = points.properties;
        solution_at(cell, points.reference, in);
        model.evaluate(in, out);
        Rheology::average_law_in_place(inputs.averaging,
                                       points.JxW,
                                       out.viscosity,
                                       out.stress_memory);
        Rheology::AveragedLaw<dim> law;
        law.viscosity = out.viscosity.front();
        if (!out.stress_memory.empty())
          law.memory = out.stress_memory.front();
        return law;
      }

    private:
      void
      solution_at(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
                  const std::vector<dealii::Point<dim>>                        &at,
                  Rheology::MaterialInputs<dim>                                &in)
      {
        const unsigned int n = at.size();
        in.time              = inputs.time;
        in.elastic_time_step = inputs.elastic_time_step;
        velocity.evaluate(cell, dealii::make_array_view(at), solution, true);
        pressure_shapes.reinit(at);
        cell->get_dof_values(solution, values.begin(), values.end());
        in.strain_rate.resize(n);
        in.spin.resize(n);
        in.pressure.resize(n);
        for (unsigned int q = 0; q < n; ++q)
        {
          const auto G      = velocity.gradient(q);
          in.strain_rate[q] = dealii::symmetrize(G);
          in.spin[q]        = 0.5 * (G - dealii::transpose(G));
          in.pressure[q]    = pressure_shapes.pressure(q, values);
        }
        if (inputs.temperature)
          inputs.temperature(cell, at, in.temperature);
      }

      const dealii::TrilinosWrappers::MPI::BlockVector &solution;
      const HistoryInputs<dim>                         &inputs;
      FE::PointVelocity<dim>                            velocity;
      FE::PressureShapes<dim>                           pressure_shapes;
      std::vector<double>                               values;
      std::vector<dealii::Point<dim>>                   reference;
      FE::CellIntegrationPoints<dim>                    points;
      Rheology::MaterialOutputs<dim>                    out;
    };
  } // namespace

  template <int dim>
  void
  update_particle_history(const FE::StokesDofs<dim>                        &dofs,
                          const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                          Swarm::ParticleSet<dim>                          &swarm,
                          const Rheology::MaterialModel<dim>               &model,
                          const HistoryInputs<dim>                         &inputs,
                          const double                                      dt)
  {
    if (!model.has_history())
      return;
    const bool      averaged = inputs.averaging != Rheology::Averaging::none && inputs.points;
    CellInputs<dim> cell_inputs(dofs, swarm.mapping(), solution, inputs);
    Rheology::MaterialInputs<dim> in;
    std::vector<double *>         history;
    for (const auto &cell : dofs.dof_handler().active_cell_iterators())
    {
      if (!cell->is_locally_owned() || !cell_inputs.particles(cell, swarm, in, history))
        continue;
      if (averaged)
      {
        const auto law = cell_inputs.averaged_law(cell, model);
        model.update_history(in, dt, history, &law);
      }
      else
        model.update_history(in, dt, history);
    }
  }

  template <int dim>
  void
  record_particle_yield_state(const FE::StokesDofs<dim>                        &dofs,
                              const dealii::TrilinosWrappers::MPI::BlockVector &solution,
                              Swarm::ParticleSet<dim>                          &swarm,
                              const Rheology::MaterialModel<dim>               &model,
                              const HistoryInputs<dim>                         &inputs)
  {
    if (!model.has_yield_state())
      return;
    CellInputs<dim>               cell_inputs(dofs, swarm.mapping(), solution, inputs);
    Rheology::MaterialInputs<dim> in;
    std::vector<double *>         history;
    for (const auto &cell : dofs.dof_handler().active_cell_iterators())
      if (cell->is_locally_owned() && cell_inputs.particles(cell, swarm, in, history))
        model.record_yield_state(in, history);
  }

  template void
  update_particle_history<2>(const FE::StokesDofs<2> &,
                             const dealii::TrilinosWrappers::MPI::BlockVector &,
                             Swarm::ParticleSet<2> &,
                             const Rheology::MaterialModel<2> &,
                             const HistoryInputs<2> &,
                             double);
  template void
  update_particle_history<3>(const FE::StokesDofs<3> &,
                             const dealii::TrilinosWrappers::MPI::BlockVector &,
                             Swarm::ParticleSet<3> &,
                             const Rheology::MaterialModel<3> &,
                             const HistoryInputs<3> &,
                             double);
  template void
  record_particle_yield_state<2>(const FE::StokesDofs<2> &,
                                 const dealii::TrilinosWrappers::MPI::BlockVector &,
                                 Swarm::ParticleSet<2> &,
                                 const Rheology::MaterialModel<2> &,
                                 const HistoryInputs<2> &);
  template void
  record_particle_yield_state<3>(const FE::StokesDofs<3> &,
                                 const dealii::TrilinosWrappers::MPI::BlockVector &,
                                 Swarm::ParticleSet<3> &,
                                 const Rheology::MaterialModel<3> &,
                                 const HistoryInputs<3> &);
} // namespace strata::Stokes

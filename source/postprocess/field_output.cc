// Postprocessor: the fields (and the particles) of an output step as VTU,
// listed in solution.pvd once their files are complete.

#include <deal.II/base/mpi.h>
#include <strata/core/input_error.h>
#include <strata/output/particle_writer.h>
#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class FieldOutput : public Postprocessor<dim>
    {
    public:
      explicit FieldOutput(const Sources<dim> &sources)
          : sources(sources)
      {
      }

      void
      execute(const StepState<dim> &state, Output::StatisticsTable &) override
      {
        if (!state.write_fields)
          return;
        auto &pvd = *sources.pvd;
        pvd.add(state.time,
                0,
                sources.fields->write(state.step,
                                      state.time,
                                      *state.dofs,
                                      *state.mapping,
                                      *state.solution,
                                      *sources.cell_fields,
                                      sources.scene->material_names,
                                      sources.temperature_dofs,
                                      sources.temperature));
        if (sources.lagrangian)
          pvd.add(state.time,
                  1,
                  Output::write_particles(sources.lagrangian->swarm(),
                                          sources.scene->material_names,
                                          *sources.output_directory,
                                          state.step,
                                          state.time,
                                          sources.comm));
        // The index only after its files are complete; a failed write stops
        // every rank.
        std::string problem;
        if (dealii::Utilities::MPI::this_mpi_process(sources.comm) == 0)
          try
          {
            pvd.write();
          }
          catch (const Core::RunError &e)
          {
            problem = e.what();
          }
        problem = dealii::Utilities::MPI::broadcast(sources.comm, problem, 0);
        if (!problem.empty())
          throw Core::RunError(problem);
      }

    private:
      const Sources<dim> sources;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_field_output(const Sources<dim> &sources)
  {
    return std::make_unique<FieldOutput<dim>>(sources);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_field_output<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_field_output<3>(const Sources<3> &);
} // namespace strata::Postprocess

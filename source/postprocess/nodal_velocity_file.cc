// Postprocessor: nodal_velocity.csv of the first step (a reference for
// 'Postprocess/Reference nodal velocity' of other runs).

#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class NodalVelocityFile : public Postprocessor<dim>
    {
    public:
      explicit NodalVelocityFile(std::string filename)
          : filename(std::move(filename))
      {
      }

      void
      execute(const StepState<dim> &state, Output::StatisticsTable &) override
      {
        if (state.step == 0)
          write_nodal_velocity(*state.dofs, *state.mapping, *state.solution, filename);
      }

    private:
      const std::string filename;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_nodal_velocity_file(const Sources<dim> &sources)
  {
    return std::make_unique<NodalVelocityFile<dim>>(*sources.output_directory +
                                                    "/nodal_velocity.csv");
  }

  template std::unique_ptr<Postprocessor<2>>
  make_nodal_velocity_file<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_nodal_velocity_file<3>(const Sources<3> &);
} // namespace strata::Postprocess

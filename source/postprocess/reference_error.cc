// Postprocessor: the error against a reference nodal velocity (the paper's
// eq. 16; statistics.csv 'velocity_error').

#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class ReferenceError : public Postprocessor<dim>
    {
    public:
      explicit ReferenceError(const ReferenceVelocity<dim> &reference)
          : reference(reference)
      {
      }

      void
      execute(const StepState<dim> &state, Output::StatisticsTable &s) override
      {
        s.set("velocity_error", reference.error(*state.dofs, *state.mapping, *state.solution));
      }

    private:
      const ReferenceVelocity<dim> &reference;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_reference_error(const Sources<dim> &sources)
  {
    return std::make_unique<ReferenceError<dim>>(*sources.reference);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_reference_error<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_reference_error<3>(const Sources<3> &);
} // namespace strata::Postprocess

// Postprocessor: the corners of a box whose faces move (statistics.csv).

#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class BoxColumns : public Postprocessor<dim>
    {
    public:
      explicit BoxColumns(const Mesh::MovingBox<dim> &box)
          : box(box)
      {
      }

      void
      execute(const StepState<dim> &, Output::StatisticsTable &s) override
      {
        for (unsigned int d = 0; d < dim; ++d)
        {
          const std::string axis(1, "xyz"[d]);
          s.set("box_lower_" + axis, box.lower()[d]);
          s.set("box_upper_" + axis, box.upper()[d]);
        }
      }

    private:
      const Mesh::MovingBox<dim> &box;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_box_columns(const Sources<dim> &sources)
  {
    return std::make_unique<BoxColumns<dim>>(*sources.box);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_box_columns<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_box_columns<3>(const Sources<3> &);
} // namespace strata::Postprocess

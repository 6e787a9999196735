// Postprocessor: the height of a free surface (statistics.csv).

#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class SurfaceColumns : public Postprocessor<dim>
    {
    public:
      explicit SurfaceColumns(const Mesh::FreeSurface<dim> &surface)
          : surface(surface)
      {
      }

      void
      execute(const StepState<dim> &, Output::StatisticsTable &s) override
      {
        // The vertical coordinate of the surface's lowest and highest
        // vertices.
        const auto [low, high] = surface.height_range();
        s.set("surface_min", low);
        s.set("surface_max", high);
      }

    private:
      const Mesh::FreeSurface<dim> &surface;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_surface_columns(const Sources<dim> &sources)
  {
    return std::make_unique<SurfaceColumns<dim>>(*sources.free_surface);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_surface_columns<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_surface_columns<3>(const Sources<3> &);
} // namespace strata::Postprocess

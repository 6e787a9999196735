// Postprocessor: the volume and mean height of every material but the first
// (the matrix), e.g. settling crystals (statistics.csv).

#include <strata/postprocess/particle_statistics.h>
#include <strata/postprocess/postprocessors.h>

namespace strata::Postprocess
{
  namespace
  {
    template <int dim>
    class MaterialColumns : public Postprocessor<dim>
    {
    public:
      MaterialColumns(Swarm::LagrangianPoints<dim> &lagrangian, std::vector<std::string> names)
          : lagrangian(lagrangian)
          , names(std::move(names))
      {
      }

      void
      execute(const StepState<dim> &, Output::StatisticsTable &s) override
      {
        const auto c = material_centroids(lagrangian.swarm(), names.size());
        for (unsigned int m = 1; m < c.size(); ++m)
        {
          s.set(names[m] + "_volume", c[m].first);
          s.set(names[m] + "_mean_height", c[m].second[dim - 1]);
        }
      }

    private:
      Swarm::LagrangianPoints<dim>  &lagrangian;
      const std::vector<std::string> names;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Postprocessor<dim>>
  make_material_columns(const Sources<dim> &sources)
  {
    return std::make_unique<MaterialColumns<dim>>(*sources.lagrangian,
                                                  sources.scene->material_names);
  }

  template std::unique_ptr<Postprocessor<2>>
  make_material_columns<2>(const Sources<2> &);
  template std::unique_ptr<Postprocessor<3>>
  make_material_columns<3>(const Sources<3> &);
} // namespace strata::Postprocess

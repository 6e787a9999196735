#include <strata/scenes/benchmarks.h>
#include <strata/scenes/manufactured_solution.h>

namespace strata::Scenes
{
  namespace
  {
    template <int dim>
    class ManufacturedFunction : public dealii::Function<dim>
    {
    public:
      explicit ManufacturedFunction(const ManufacturedSolution<dim> &s)
          : dealii::Function<dim>(dim + 1)
          , s(s)
      {
      }

      double
      value(const dealii::Point<dim> &p, const unsigned int c) const override
      {
        return c == dim ? s.pressure(p) : s.velocity(p)[c];
      }

    private:
      const ManufacturedSolution<dim> &s;
    };

    /** Viscosity from position, no density, the manufactured body force. */
    template <int dim>
    class ManufacturedMaterial : public Rheology::MaterialModel<dim>
    {
    public:
      explicit ManufacturedMaterial(const ManufacturedSolution<dim> &s)
          : s(s)
      {
      }

      void
      evaluate(const Rheology::MaterialInputs<dim> &in,
               Rheology::MaterialOutputs<dim>      &out) const override
      {
        out.resize(in.size());
        out.additional_force.resize(in.size());
        for (unsigned int q = 0; q < in.size(); ++q)
        {
          out.viscosity[q]        = s.viscosity(in.position[q]);
          out.density[q]          = 0;
          out.additional_force[q] = s.body_force(in.position[q]);
        }
      }

    private:
      const ManufacturedSolution<dim> &s;
    };

    template <int dim>
    class Manufactured : public Benchmark<dim>
    {
    public:
      explicit Manufactured(const BenchmarkParameters &p)
          : solution(p.manufactured_contrast)
          , function(solution)
      {
      }

      std::vector<std::string>
      material_names() const override
      {
        return {"fluid"};
      }

      unsigned int
      material_at(const dealii::Point<dim> &) const override
      {
        return 0;
      }

      std::unique_ptr<Rheology::MaterialModel<dim>>
      make_material_model() const override
      {
        return std::make_unique<ManufacturedMaterial<dim>>(solution);
      }

      const dealii::Function<dim> &
      exact_solution() const override
      {
        return function;
      }

    private:
      ManufacturedSolution<dim> solution;
      ManufacturedFunction<dim> function;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Benchmark<dim>>
  make_manufactured(const BenchmarkParameters &parameters)
  {
    return std::make_unique<Manufactured<dim>>(parameters);
  }

  template std::unique_ptr<Benchmark<2>>
  make_manufactured<2>(const BenchmarkParameters &);
  template std::unique_ptr<Benchmark<3>>
  make_manufactured<3>(const BenchmarkParameters &);
} // namespace strata::Scenes

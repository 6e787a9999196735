#include <strata/scenes/benchmarks.h>
#include <strata/scenes/solkz_solution.h>

namespace strata::Scenes
{
  namespace
  {
    class SolKzFunction : public dealii::Function<2>
    {
    public:
      explicit SolKzFunction(const SolKzSolution &s)
          : dealii::Function<2>(3)
          , s(s)
      {
      }

      double
      value(const dealii::Point<2> &p, const unsigned int c) const override
      {
        if (c == 2)
          return s.pressure(p[0], p[1]);
        return s.velocity(p[0], p[1])[c];
      }

    private:
      const SolKzSolution &s;
    };

    /** Smooth coefficients: both from position only. */
    class SolKzMaterial : public Rheology::MaterialModel<2>
    {
    public:
      explicit SolKzMaterial(const SolKzSolution &s)
          : s(s)
      {
      }

      void
      evaluate(const Rheology::MaterialInputs<2> &in,
               Rheology::MaterialOutputs<2>      &out) const override
      {
        out.resize(in.size());
        for (unsigned int q = 0; q < in.size(); ++q)
        {
          out.viscosity[q] = s.viscosity(in.position[q][1]);
          out.density[q]   = s.density(in.position[q][0], in.position[q][1]);
        }
      }

    private:
      const SolKzSolution &s;
    };

    class SolKz : public Benchmark<2>
    {
    public:
      explicit SolKz(const BenchmarkParameters &p)
          : solution(p.solkz_contrast)
          , function(solution)
      {
      }

      std::vector<std::string>
      material_names() const override
      {
        return {"fluid"};
      }

      unsigned int
      material_at(const dealii::Point<2> &) const override
      {
        return 0;
      }

      std::unique_ptr<Rheology::MaterialModel<2>>
      make_material_model() const override
      {
        return std::make_unique<SolKzMaterial>(solution);
      }

      const dealii::Function<2> &
      exact_solution() const override
      {
        return function;
      }

    private:
      SolKzSolution solution;
      SolKzFunction function;
    };
  } // namespace

  std::unique_ptr<Benchmark<2>>
  make_solkz(const BenchmarkParameters &parameters)
  {
    return std::make_unique<SolKz>(parameters);
  }
} // namespace strata::Scenes

#include <strata/scenes/benchmarks.h>
#include <strata/scenes/solcx_solution.h>

namespace strata::Scenes
{
  namespace
  {
    class SolCxFunction : public dealii::Function<2>
    {
    public:
      explicit SolCxFunction(const SolCxSolution &s)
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
      const SolCxSolution &s;
    };

    /** Viscosity from the material index, density from position. */
    class SolCxMaterial : public Rheology::MaterialModel<2>
    {
    public:
      SolCxMaterial(const double eta_left, const double eta_right)
          : eta{eta_left, eta_right}
      {
      }

      void
      evaluate(const Rheology::MaterialInputs<2> &in,
               Rheology::MaterialOutputs<2>      &out) const override
      {
        out.resize(in.size());
        for (unsigned int q = 0; q < in.size(); ++q)
        {
          out.viscosity[q] = eta[in.material[q]];
          out.density[q]   = SolCxSolution::density(in.position[q][0], in.position[q][1]);
        }
      }

    private:
      double eta[2];
    };

    class SolCx : public Benchmark<2>
    {
    public:
      explicit SolCx(const BenchmarkParameters &p)
          : eta_left(p.solcx_eta_left)
          , eta_right(p.solcx_eta_right)
          , x_jump(p.solcx_jump_position)
          , solution(eta_left, eta_right, x_jump)
          , function(solution)
      {
      }

      std::vector<std::string>
      material_names() const override
      {
        return {"left", "right"};
      }

      unsigned int
      material_at(const dealii::Point<2> &p) const override
      {
        return p[0] < x_jump ? 0 : 1;
      }

      std::unique_ptr<Rheology::MaterialModel<2>>
      make_material_model() const override
      {
        return std::make_unique<SolCxMaterial>(eta_left, eta_right);
      }

      const dealii::Function<2> &
      exact_solution() const override
      {
        return function;
      }

    private:
      double        eta_left, eta_right, x_jump;
      SolCxSolution solution;
      SolCxFunction function;
    };
  } // namespace

  std::unique_ptr<Benchmark<2>>
  make_solcx(const BenchmarkParameters &parameters)
  {
    return std::make_unique<SolCx>(parameters);
  }
} // namespace strata::Scenes

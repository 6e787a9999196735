#pragma once

#include <deal.II/base/function.h>
#include <deal.II/base/parameter_handler.h>
#include <memory>
#include <strata/core/prm_reader.h>
#include <strata/rheology/material_model.h>
#include <string>
#include <vector>

namespace strata::Scenes
{
  /** Parameters of subsection "Benchmark". */
  struct BenchmarkParameters
  {
    /** "none", "SolCx", "SolKz" or "Manufactured". */
    std::string name                  = "none";
    double      solcx_eta_left        = 1;
    double      solcx_eta_right       = 1e6;
    double      solcx_jump_position   = 0.5;
    double      solkz_contrast        = 1e6;
    double      manufactured_contrast = 100;
    /** 'Materials from = scene': the prm defines materials, boundary
     * conditions and gravity (e.g. as expressions of the same coefficients);
     * the benchmark supplies only the exact solution for the errors. */
    bool materials_from_scene = false;
    /** With name "none": the scene's exact velocity and pressure as
     * ';'-separated expressions ("u_x; u_y; p"), or empty. */
    std::string exact_solution;

    /** Whether the benchmark defines the scene (its materials, boundary
     * conditions and gravity). */
    bool
    defines_scene() const
    {
      return name != "none" && !materials_from_scene;
    }

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm, const Core::PrmReader &reader);
  };

  /**
   * A built-in benchmark: a scene on the unit square (or cube) with free slip
   * on every face, whose coefficients and analytic solution are known.
   */
  template <int dim>
  class Benchmark
  {
  public:
    virtual ~Benchmark() = default;

    /** Material names; the benchmark's layout assigns their indices. */
    virtual std::vector<std::string>
    material_names() const = 0;

    /** Material index at a point (the initial layout). */
    virtual unsigned int
    material_at(const dealii::Point<dim> &p) const = 0;

    /** Coefficients at points, from position and material index. */
    virtual std::unique_ptr<Rheology::MaterialModel<dim>>
    make_material_model() const = 0;

    /** The exact (u, p), dim + 1 components; p has zero mean. */
    virtual const dealii::Function<dim> &
    exact_solution() const = 0;

    /** Gravity magnitude along -e_vertical. */
    virtual double
    gravity() const
    {
      return 1.;
    }
  };

  /**
   * The benchmark named in @p parameters (nullptr for "none"); throws an
   * InputError if it does not exist in dimension @p dim.
   */
  template <int dim>
  std::unique_ptr<Benchmark<dim>>
  make_benchmark(const BenchmarkParameters &parameters, const Core::PrmReader &reader);
} // namespace strata::Scenes

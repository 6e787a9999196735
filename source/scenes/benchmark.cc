#include <strata/scenes/benchmark.h>
#include <strata/scenes/benchmarks.h>

namespace strata::Scenes
{
  void
  BenchmarkParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Benchmark");
    prm.declare_entry("Name",
                      "none",
                      Selection("none|SolCx|SolKz|Manufactured"),
                      "A built-in benchmark with an analytic solution, on the unit square "
                      "(SolCx, SolKz: 2D only) or cube (Manufactured: 2D and 3D), with free "
                      "slip on every face. The benchmark supplies materials, boundary "
                      "conditions, gravity and the exact solution; error norms go to "
                      "statistics.csv. 'none': the scene of the other subsections.");
    prm.declare_entry("Materials from",
                      "benchmark",
                      Selection("benchmark|scene"),
                      "'benchmark': the benchmark defines the materials, boundary "
                      "conditions and gravity. 'scene': the subsections Materials, "
                      "Boundary conditions and Gravity do (e.g. the benchmark's "
                      "coefficients written as expressions, prm/benchmarks/"
                      "solkz-expression.prm), and the benchmark supplies only the "
                      "exact solution that the errors are measured against; the box "
                      "must still be the unit one.");
    prm.declare_entry("Exact solution",
                      "",
                      Anything(),
                      "With 'Name = none': the exact solution of the scene, the "
                      "velocity components and the pressure as muparser expressions "
                      "of x, y, (z,) t and the 'Materials/Constants', separated by "
                      "';' ('u_x; u_y; p' in 2D, 'u_x; u_y; u_z; p' in 3D); the "
                      "error norms (u_L2, p_L2, ...) then go to statistics.csv as for "
                      "a built-in benchmark. The pressure is compared as it is: in a "
                      "closed box, where the computed pressure has zero mean, give it "
                      "with zero mean.");
    prm.enter_subsection("SolCx");
    prm.declare_entry("Viscosity left",
                      "1",
                      Double(0),
                      "Viscosity left of the jump (nondimensional).");
    prm.declare_entry("Viscosity right", "1e6", Double(0), "Viscosity right of the jump.");
    prm.declare_entry("Jump position",
                      "0.5",
                      Double(0.01, 0.99),
                      "x where the viscosity jumps. The standard SolCx has "
                      "1/2, a cell face of every 2^n mesh; 1/3 puts the jump "
                      "inside cells of any such mesh (the analytic solution "
                      "holds for any position).");
    prm.leave_subsection();
    prm.enter_subsection("SolKz");
    prm.declare_entry("Viscosity contrast",
                      "1e6",
                      Double(1),
                      "eta(top) / eta(bottom); eta = exp(2 B z) with "
                      "B = ln(contrast) / 2.");
    prm.leave_subsection();
    prm.enter_subsection("Manufactured");
    prm.declare_entry("Viscosity contrast",
                      "100",
                      Double(1),
                      "eta at the corner (1,..,1) over eta at the origin; "
                      "eta = exp(ln(contrast) sum_i x_i / dim).");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void
  BenchmarkParameters::parse_parameters(dealii::ParameterHandler &prm,
                                        const Core::PrmReader    &reader)
  {
    prm.enter_subsection("Benchmark");
    name                 = prm.get("Name");
    materials_from_scene = prm.get("Materials from") == "scene";
    exact_solution       = prm.get("Exact solution");
    prm.enter_subsection("SolCx");
    solcx_eta_left      = prm.get_double("Viscosity left");
    solcx_eta_right     = prm.get_double("Viscosity right");
    solcx_jump_position = prm.get_double("Jump position");
    prm.leave_subsection();
    prm.enter_subsection("SolKz");
    solkz_contrast = prm.get_double("Viscosity contrast");
    prm.leave_subsection();
    prm.enter_subsection("Manufactured");
    manufactured_contrast = prm.get_double("Viscosity contrast");
    prm.leave_subsection();
    prm.leave_subsection();
    if (name != "none" && exact_solution.find_first_not_of(" \t") != std::string::npos)
      Core::throw_input_error(reader,
                              "Benchmark/Exact solution",
                              "is set, but 'Benchmark/Name = " + name +
                                "' has its own exact solution; remove one of the two");
    if (materials_from_scene && name == "none")
      Core::throw_input_error(reader,
                              "Benchmark/Materials from",
                              "is 'scene', but 'Benchmark/Name' is none: name the benchmark "
                              "whose exact solution the errors are measured against");
  }

  template <int dim>
  std::unique_ptr<Benchmark<dim>>
  make_benchmark(const BenchmarkParameters &parameters, const Core::PrmReader &reader)
  {
    if (parameters.name == "none")
      return nullptr;
    if (parameters.name == "Manufactured")
      return make_manufactured<dim>(parameters);
    if constexpr (dim == 2)
    {
      if (parameters.name == "SolCx")
        return make_solcx(parameters);
      return make_solkz(parameters);
    }
    Core::throw_input_error(reader,
                            "Benchmark/Name",
                            parameters.name + " is a 2D benchmark; set 'Dimension = 2' or use "
                                              "'Manufactured' in 3D");
  }

  template std::unique_ptr<Benchmark<2>>
  make_benchmark<2>(const BenchmarkParameters &, const Core::PrmReader &);
  template std::unique_ptr<Benchmark<3>>
  make_benchmark<3>(const BenchmarkParameters &, const Core::PrmReader &);
} // namespace strata::Scenes

#include <strata/core/named_list.h>
#include <strata/core/nearest_name.h>
#include <strata/energy/temperature_parameters.h>
#include <strata/mesh/box.h>

namespace strata::Energy
{
  void
  TemperatureParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Temperature");
    prm.declare_entry("Model temperature",
                      "false",
                      Bool(),
                      "Whether the scene has a temperature field, advected and "
                      "diffused with the flow (dT/dt + u . grad T = kappa "
                      "laplace T + H). Without it no temperature exists in the "
                      "run.");
    prm.declare_entry("Degree",
                      "0",
                      Integer(0, 2),
                      "Polynomial degree of the continuous temperature element "
                      "(FE_Q); 0: the degree of the velocity (1 for Q1-P0, 2 for "
                      "Q2-P1disc).");
    prm.declare_entry("Initial temperature",
                      "0",
                      Anything(),
                      "Initial temperature (K, or nondimensional): a muparser "
                      "expression of x, y (, z) and the 'Constants'.");
    prm.declare_entry("Initial temperature file",
                      "",
                      Anything(),
                      "Start from the temperature.csv that an earlier run wrote "
                      "('Write final temperature'), e.g. a steady convection "
                      "state, instead of 'Initial temperature'. Its mesh must "
                      "contain every temperature node of this one (the same mesh, "
                      "or a finer one). Relative to the working directory.");
    prm.declare_entry("Write final temperature",
                      "false",
                      Bool(),
                      "Write temperature.csv into the output folder at the end of "
                      "the run: x, y, (z,) T at every temperature node, to start "
                      "another run from ('Initial temperature file').");
    prm.declare_entry("Constants",
                      "",
                      Anything(),
                      "Named constants for the temperature expressions, e.g. "
                      "'A = 0.1'. pi is always defined.");
    prm.declare_entry("Fixed temperature",
                      "",
                      Anything(),
                      "Faces held at a prescribed temperature, 'face: expression' "
                      "entries separated by ';', e.g. 'bottom: 1; top: 0' (faces "
                      "left, right, bottom, top, front, back; expressions of x, y, "
                      "(z,) t). Every other face is insulating (zero flux).");
    prm.declare_entry("Diffusivity", "1", Double(0), "Thermal diffusivity kappa (m^2/s).");
    prm.declare_entry("Internal heating",
                      "0",
                      Double(),
                      "Internal heat source H = Q / (rho c) (K/s).");
    prm.declare_entry("Thermal expansion",
                      "0",
                      Double(0),
                      "Thermal expansion alpha (1/K) of the Boussinesq buoyancy: "
                      "the body force gets -rho_ref alpha (T - T_ref) g, beside "
                      "the materials' own rho g. Nondimensional convection: "
                      "alpha = 1, rho_ref = 1 and 'Gravity/Magnitude' = Ra gives "
                      "Ra T upward (doc/energy.md).");
    prm.declare_entry("Reference density",
                      "1",
                      Double(0),
                      "rho_ref of the thermal buoyancy (kg/m^3).");
    prm.declare_entry("Reference temperature", "0", Double(), "T_ref of the thermal buoyancy (K).");
    prm.declare_entry("Stabilization",
                      "SUPG",
                      Selection("SUPG|entropy viscosity|none"),
                      "Stabilisation of the advection term (needed at cell Peclet "
                      "numbers above 1): SUPG, streamline-upwind Petrov-Galerkin "
                      "on the whole residual; entropy viscosity, the artificial "
                      "diffusion of Guermond, Pasquetti and Popov (2011), large "
                      "only where the residual is; or none (plain Galerkin). "
                      "doc/method.md section 7, doc/energy.md for the comparison.");
    prm.declare_entry("Entropy viscosity beta",
                      "0.052",
                      Double(0),
                      "beta of the entropy viscosity's upper bound beta h |u| "
                      "(h the cell diameter, |u| the cell's largest speed).");
    prm.declare_entry("Entropy viscosity cR",
                      "0.11",
                      Double(0),
                      "c_R of the entropy viscosity's residual part c_R h^2 "
                      "|R_E| / |E - mean E|_max.");
    prm.declare_entry("Time discretization",
                      "BDF2",
                      Selection("BDF2|theta"),
                      "BDF2: second-order backward differences with variable step "
                      "(the first step backward Euler), L-stable, so that large "
                      "steps damp instead of oscillating; theta: the theta scheme "
                      "of 'Theta'. The velocity is that of the Stokes solve at the "
                      "start of the step.");
    prm.declare_entry("Theta",
                      "0.5",
                      Double(0.5, 1),
                      "With 'Time discretization = theta': 0.5 Crank-Nicolson "
                      "(second order), 1 backward Euler (first order, most "
                      "damping).");
    prm.declare_entry("Solver tolerance",
                      "1e-10",
                      Double(0, 1),
                      "Relative residual of the GMRES solve of each temperature "
                      "step.");
    prm.declare_entry("Coupling iterations",
                      "1",
                      Integer(1, 100),
                      "Most temperature solves per time step. 1: the flow is "
                      "solved once per step and the temperature step takes the "
                      "velocity at its start (explicit coupling; no step carries "
                      "the fastest point more than a quarter of the box). More: "
                      "after the temperature step the flow is solved again with "
                      "the new temperature and the step repeated with the new "
                      "velocity, until T changes by less than 'Coupling "
                      "tolerance' (the fixed point of the implicit coupling; a "
                      "step may then carry the fastest point across the box). A "
                      "step whose iterations do not converge is repeated with "
                      "half its length, and the steps after it grow back by 1.2 "
                      "per step whose iterations converge. doc/method.md "
                      "section 7, doc/energy.md.");
    prm.declare_entry("Coupling tolerance",
                      "1e-4",
                      Double(0, 1),
                      "With 'Coupling iterations' above 1: the iterations of a "
                      "step end once the largest change of T between two of them "
                      "is below this fraction of the temperature range. Unused "
                      "with 'Coupling iterations = 1' (so that a scene that "
                      "iterates can be run once without, by setting only that).");
    prm.leave_subsection();
  }

  void
  TemperatureParameters::parse_parameters(dealii::ParameterHandler &prm,
                                          const Core::PrmReader    &reader,
                                          const unsigned int        dim)
  {
    prm.enter_subsection("Temperature");
    enabled                              = prm.get_bool("Model temperature");
    degree                               = prm.get_integer("Degree");
    initial_temperature                  = prm.get("Initial temperature");
    initial_file                         = prm.get("Initial temperature file");
    write_final                          = prm.get_bool("Write final temperature");
    const std::string constants_text     = prm.get("Constants");
    const std::string fixed_text         = prm.get("Fixed temperature");
    diffusivity                          = prm.get_double("Diffusivity");
    internal_heating                     = prm.get_double("Internal heating");
    thermal_expansion                    = prm.get_double("Thermal expansion");
    reference_density                    = prm.get_double("Reference density");
    reference_temperature                = prm.get_double("Reference temperature");
    const std::string stabilization_name = prm.get("Stabilization");
    stabilization                        = stabilization_name == "SUPG" ? Stabilization::supg :
                                           stabilization_name == "entropy viscosity" ? Stabilization::entropy_viscosity :
                                                                                       Stabilization::none;
    entropy_beta                         = prm.get_double("Entropy viscosity beta");
    entropy_cr                           = prm.get_double("Entropy viscosity cR");
    time_scheme = prm.get("Time discretization") == "BDF2" ? TimeScheme::bdf2 : TimeScheme::theta;
    theta       = prm.get_double("Theta");
    solver_tolerance    = prm.get_double("Solver tolerance");
    coupling_iterations = prm.get_integer("Coupling iterations");
    coupling_tolerance  = prm.get_double("Coupling tolerance");
    prm.leave_subsection();

    constants = Core::parse_constants(constants_text, reader, "Temperature/Constants");

    fixed.clear();
    std::vector<std::string> faces;
    for (unsigned int id = 0; id < 2 * dim; ++id)
      faces.push_back(Mesh::face_name(id, dim));
    for (const auto &entry : Core::split_list(fixed_text, ';'))
    {
      const auto colon = entry.find(':');
      if (colon == std::string::npos)
        Core::throw_input_error(reader,
                                "Temperature/Fixed temperature",
                                "has '" + entry +
                                  "'; expected 'face: expression', e.g. "
                                  "'bottom: 1'");
      const auto   words = Core::split_list(entry.substr(0, colon));
      const auto   face  = words.empty() ? std::string() : words[0];
      unsigned int id    = 0;
      while (id < faces.size() && faces[id] != face)
        ++id;
      if (id == faces.size())
        Core::throw_input_error(reader,
                                "Temperature/Fixed temperature",
                                "names the face '" + face + "'; faces are " +
                                  (dim == 2 ? "left, right, bottom, top" :
                                              "left, right, bottom, top, front, back") +
                                  Core::did_you_mean(face, faces));
      for (const auto &f : fixed)
        if (f.first == id)
          Core::throw_input_error(reader,
                                  "Temperature/Fixed temperature",
                                  "names the face '" + face + "' twice");
      fixed.emplace_back(id, entry.substr(colon + 1));
    }
    if (!initial_file.empty() && reader.is_changed("Temperature/Initial temperature"))
      Core::throw_input_error(reader,
                              "Temperature/Initial temperature file",
                              "is set together with 'Temperature/Initial temperature'; "
                              "give one of them");
    if (time_scheme == TimeScheme::bdf2 && reader.is_changed("Temperature/Theta"))
      Core::throw_input_error(reader,
                              "Temperature/Theta",
                              "is set, but 'Temperature/Time discretization' is BDF2; "
                              "set 'Time discretization = theta' to use it");
    for (const char *name : {"Entropy viscosity beta", "Entropy viscosity cR"})
      if (stabilization != Stabilization::entropy_viscosity &&
          reader.is_changed(std::string("Temperature/") + name))
        Core::throw_input_error(reader,
                                std::string("Temperature/") + name,
                                "is set, but 'Temperature/Stabilization' is not "
                                "'entropy viscosity'");
    if (!enabled && coupling_iterations > 1)
      Core::throw_input_error(reader,
                              "Temperature/Coupling iterations",
                              "is above 1, but 'Temperature/Model temperature' is false "
                              "(there is no temperature to couple the flow to)");
    if (!enabled && !fixed.empty())
      Core::throw_input_error(reader,
                              "Temperature/Fixed temperature",
                              "is set, but 'Temperature/Model temperature' is false");
  }
} // namespace strata::Energy

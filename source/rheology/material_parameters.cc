#include <algorithm>
#include <cctype>
#include <cmath>
#include <deal.II/base/numbers.h>
#include <limits>
#include <map>
#include <set>
#include <strata/core/named_list.h>
#include <strata/core/nearest_name.h>
#include <strata/rheology/material_parameters.h>
#include <strata/rheology/property_expression.h>
#include <tuple>

namespace strata::Rheology
{
  namespace
  {
    /** Where a material property that varies in space goes today. */
    const std::string layout_hint =
      "for a value that varies in space, give the regions their own materials with "
      "'Materials/Layout' ('Materials/Density' and 'Materials/Viscosity' take expressions)";
  } // namespace

  bool
  MaterialParameters::any_elastic() const
  {
    return std::find(elastic.begin(), elastic.end(), true) != elastic.end();
  }

  bool
  MaterialParameters::any_plastic() const
  {
    return std::find(plastic.begin(), plastic.end(), true) != plastic.end();
  }

  bool
  MaterialParameters::creep_is_nonlinear(const unsigned int m) const
  {
    return (dislocation[m] && (dislocation_law[m].stress_exponent != 1 ||
                               dislocation_law[m].activation_volume != 0)) ||
           (diffusion[m] && diffusion_law[m].activation_volume != 0);
  }

  std::string
  MaterialParameters::creep_parameter_using_temperature() const
  {
    for (unsigned int m = 0; m < names.size(); ++m)
      for (const auto &[name, on, law] :
           {std::tuple{"Diffusion", diffusion[m], &diffusion_law[m]},
            std::tuple{"Dislocation", dislocation[m], &dislocation_law[m]}})
      {
        if (on && law->activation_energy != 0)
          return std::string("Materials/") + name + " activation energy";
        if (on && law->activation_volume != 0)
          return std::string("Materials/") + name + " activation volume";
      }
    return "";
  }

  ViscosityWithDerivative
  MaterialParameters::creep_viscosity(const unsigned int             m,
                                      const ViscosityWithDerivative &viscous_part,
                                      CreepState                     state) const
  {
    ViscosityWithDerivative eta{std::numeric_limits<double>::infinity(), 0.};
    if (viscous[m])
      eta = viscous_part;
    if (!has_creep_law(m))
      return eta;
    if (!(state.strain_rate > 0))
      state.strain_rate = reference_strain_rate[m];
    state.grain_size   = grain_size[m];
    state.gas_constant = gas_constant;
    if (diffusion[m])
      eta = harmonic_sum(eta, Rheology::creep_viscosity(diffusion_law[m], state));
    if (dislocation[m])
      eta = harmonic_sum(eta, Rheology::creep_viscosity(dislocation_law[m], state));
    return eta;
  }

  std::string
  MaterialParameters::expression_using(const std::string &variable) const
  {
    for (const auto &[path, list] : {std::pair{"Materials/Density", &density_expression},
                                     std::pair{"Materials/Viscosity", &viscosity_expression}})
      for (const auto &e : *list)
        if (!e.empty() && PropertyExpression(e, dim, constants).uses(variable))
          return path;
    return "";
  }

  void
  MaterialParameters::parse_property(const std::string        &key,
                                     const std::string        &text,
                                     const Core::PrmReader    &reader,
                                     std::vector<double>      &values,
                                     std::vector<std::string> &expressions) const
  {
    const std::string  path    = "Materials/" + key;
    const auto         entries = Core::parse_material_entries(text, names, reader, path);
    const unsigned int n       = names.size();
    values.assign(n, std::numeric_limits<double>::quiet_NaN());
    expressions.assign(n, "");
    for (unsigned int m = 0; m < n; ++m)
    {
      if (Core::is_number(entries[m]))
      {
        values[m] = Core::parse_number(entries[m], reader, path);
        if (key == "Viscosity" && !(values[m] > 0))
          Core::throw_input_error(reader,
                                  path,
                                  "must be positive (material '" + names[m] + "' has " +
                                    Core::format_number(values[m]) + ")");
        continue;
      }
      try
      {
        PropertyExpression e(entries[m], dim, constants);
        // One evaluation, so that a misspelt function shows here.
        PropertyPoint probe;
        probe.edot = 1;
        (void)e.value(probe);
      }
      catch (const std::exception &error)
      {
        Core::throw_input_error(reader, path, "of material '" + names[m] + "': " + error.what());
      }
      expressions[m] = entries[m];
    }
  }

  void
  MaterialParameters::parse_creep_laws(
    const std::function<std::vector<double>(const std::string &,
                                            const std::vector<bool> &,
                                            const std::string &)>         &required,
    const std::function<std::vector<double>(const std::string &, double)> &values,
    const Core::PrmReader                                                 &reader)
  {
    const unsigned int n = names.size();
    for (auto [name, on, laws] :
         {std::tuple{std::string("Diffusion"), &diffusion, &diffusion_law},
          std::tuple{std::string("Dislocation"), &dislocation, &dislocation_law}})
    {
      const std::string what   = name == "Diffusion" ? "diffusion creep" : "dislocation creep";
      const auto        A      = required(name + " prefactor", *on, what);
      const auto        E      = values(name + " activation energy", 0.);
      const auto        V      = values(name + " activation volume", 0.);
      const auto        n_or_m = name == "Diffusion" ? values("Diffusion grain size exponent", 0.) :
                                                       values("Dislocation stress exponent", 1.);
      laws->assign(n, CreepParameters());
      for (unsigned int m = 0; m < n; ++m)
      {
        if (!(*on)[m])
          continue;
        auto &law             = (*laws)[m];
        law.prefactor         = A[m];
        law.activation_energy = E[m];
        law.activation_volume = V[m];
        if (name == "Diffusion")
          law.grain_size_exponent = n_or_m[m];
        else
          law.stress_exponent = n_or_m[m];
        if (!(law.stress_exponent >= 1))
          Core::throw_input_error(reader,
                                  "Materials/Dislocation stress exponent",
                                  "must be at least 1 (material '" + names[m] + "' has " +
                                    Core::format_number(law.stress_exponent) + ")");
        if (law.activation_energy < 0)
          Core::throw_input_error(reader,
                                  "Materials/" + name + " activation energy",
                                  "must not be negative (material '" + names[m] + "')");
      }
    }
    std::vector<bool> grain_size_dependent(n, false);
    for (unsigned int m = 0; m < n; ++m)
      grain_size_dependent[m] = diffusion[m] && diffusion_law[m].grain_size_exponent != 0;
    grain_size =
      required("Grain size", grain_size_dependent, "grain-size dependent diffusion creep");
  }

  void
  MaterialParameters::parse_rheology(const std::string                        &rheology_text,
                                     const std::map<std::string, std::string> &text,
                                     const Core::PrmReader                    &reader)
  {
    const unsigned int n = names.size();
    for (auto *parts : {&viscous, &diffusion, &dislocation, &elastic, &plastic})
      parts->assign(n, false);
    const auto laws =
      Core::parse_material_words(rheology_text, names, reader, "Materials/Rheology", "viscous");
    const std::vector<std::string> known{"viscous",
                                         "diffusion",
                                         "dislocation",
                                         "elastic",
                                         "plastic"};
    for (unsigned int m = 0; m < n; ++m)
    {
      for (const auto &part : Core::split_list(laws[m], '+'))
      {
        const auto it = std::find(known.begin(), known.end(), part);
        if (it == known.end())
          Core::throw_input_error(reader,
                                  "Materials/Rheology",
                                  "material '" + names[m] + "' has an unknown part '" + part + "'" +
                                    Core::did_you_mean(part, known) +
                                    "; parts are viscous, diffusion, dislocation, elastic and "
                                    "plastic, joined by '+'");
        std::vector<bool> *flags[]      = {&viscous, &diffusion, &dislocation, &elastic, &plastic};
        (*flags[it - known.begin()])[m] = true;
      }
      if (!viscous[m] && !has_creep_law(m))
        Core::throw_input_error(reader,
                                "Materials/Rheology",
                                "material '" + names[m] +
                                  "' needs a creep mechanism: 'viscous', 'diffusion' or "
                                  "'dislocation' (every law has a viscosity; e.g. "
                                  "'viscous+elastic', 'diffusion+dislocation+plastic')");
    }

    const auto values = [&](const std::string &key, const double fallback)
    {
      return Core::parse_material_values(text.at(key),
                                         names,
                                         reader,
                                         "Materials/" + key,
                                         true,
                                         fallback,
                                         layout_hint);
    };
    const auto required =
      [&](const std::string &key, const std::vector<bool> &needed, const std::string &what)
    {
      const auto v = values(key, std::numeric_limits<double>::quiet_NaN());
      for (unsigned int m = 0; m < n; ++m)
        if (needed[m] && !(v[m] > 0))
          Core::throw_input_error(reader,
                                  "Materials/" + key,
                                  "needs a positive value for the " + what + " material '" +
                                    names[m] + "'");
      return v;
    };
    shear_modulus   = required("Shear modulus", elastic, "elastic");
    const auto C    = required("Yield stress", plastic, "plastic");
    const auto phi  = values("Friction angle", 0.);
    const auto soft = values("Softened yield stress", std::numeric_limits<double>::quiet_NaN());
    const auto soft_strain = values("Softening strain", 0.);
    const auto tensile     = values("Tensile strength", -1.);
    stress_exponent        = values("Stress exponent", 1.);
    reference_strain_rate  = values("Reference strain rate", 1.);
    temperature_factor     = values("Temperature factor", 0.);
    bulk_viscosity         = values("Bulk viscosity", 0.);
    minimum_viscosity      = values("Minimum viscosity", 0.);
    maximum_viscosity      = values("Maximum viscosity", 0.);
    for (unsigned int m = 0; m < n; ++m)
    {
      for (const auto &[key, bound] : {std::pair{"Minimum viscosity", &minimum_viscosity},
                                       std::pair{"Maximum viscosity", &maximum_viscosity}})
        if (!((*bound)[m] >= 0) || !std::isfinite((*bound)[m]))
          Core::throw_input_error(reader,
                                  std::string("Materials/") + key,
                                  "must be 0 (no bound) or positive (material '" + names[m] +
                                    "' has " + Core::format_number((*bound)[m]) + ")");
      if (minimum_viscosity[m] > 0 && maximum_viscosity[m] > 0 &&
          !(minimum_viscosity[m] < maximum_viscosity[m]))
        Core::throw_input_error(reader,
                                "Materials/Maximum viscosity",
                                "must exceed 'Minimum viscosity' (material '" + names[m] +
                                  "': " + Core::format_number(minimum_viscosity[m]) + " and " +
                                  Core::format_number(maximum_viscosity[m]) + ")");
    }
    parse_creep_laws(required, values, reader);
    yield.assign(n, YieldParameters());
    for (unsigned int m = 0; m < n; ++m)
    {
      if (phi[m] < 0 || phi[m] >= 90)
        Core::throw_input_error(reader, "Materials/Friction angle", "must be in [0, 90) degrees");
      if (!(stress_exponent[m] >= 1))
        Core::throw_input_error(reader, "Materials/Stress exponent", "must be at least 1");
      if (!(reference_strain_rate[m] > 0))
        Core::throw_input_error(reader, "Materials/Reference strain rate", "must be positive");
      if (bulk_viscosity[m] < 0)
        Core::throw_input_error(reader,
                                "Materials/Bulk viscosity",
                                "must be 0 (incompressible) or positive");
      if (!plastic[m])
        continue;
      yield[m].cohesion          = C[m];
      yield[m].friction_angle    = phi[m] * dealii::numbers::PI / 180.;
      yield[m].softened_cohesion = std::isnan(soft[m]) ? C[m] : soft[m];
      yield[m].softening_strain  = soft_strain[m];
      yield[m].tensile_strength  = tensile[m];
      if (!std::isnan(soft[m]) && !(soft_strain[m] > 0))
        Core::throw_input_error(reader,
                                "Materials/Softening strain",
                                "must be positive for material '" + names[m] +
                                  "', which has a 'Softened yield stress'");
    }
  }

  void
  MaterialParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Materials");
    prm.declare_entry("Names",
                      "fluid",
                      List(Anything(), 1),
                      "Names of the materials, comma separated. The first "
                      "fills every point that no 'Layout' region claims. "
                      "Names are letters, digits and '_'.");
    prm.declare_entry("Density",
                      "1",
                      Anything(),
                      "Density of each material (kg/m^3): one value for all, "
                      "one value per material in the order of 'Names', or "
                      "'name: value' entries. A value is a number or a muparser "
                      "expression of x, y (z in 3D), t, the temperature T (when "
                      "modelled), the pressure p (positive in compression), the "
                      "strain rate invariant edot = sqrt(D:D / 2) of the "
                      "deviatoric strain rate D, and the 'Constants', evaluated "
                      "at every integration point; commas inside parentheses do "
                      "not separate entries, e.g. 'fluid: 1, block: "
                      "1 + 0.1 * sin(pi * x)'. An expression of p or edot makes "
                      "the law nonlinear (Picard iterations).");
    prm.declare_entry("Viscosity",
                      "1",
                      Anything(),
                      "Shear viscosity of each material (Pa s), in the same "
                      "forms as 'Density' (numbers or expressions), e.g. "
                      "'exp(2 * B * y)'. It is the eta0 that 'Temperature "
                      "factor', 'Stress exponent', elasticity and plasticity "
                      "act on; it must be positive wherever it is evaluated.");
    prm.declare_entry("Layout",
                      "",
                      Anything(),
                      "Initial material layout: regions 'name: condition' separated by ';'. "
                      "A condition is a muparser expression of the coordinates x, y (and z in "
                      "3D) and the 'Constants'; it claims the points where it is nonzero, "
                      "e.g. 'block: (x-0.5)^2 + (y-0.7)^2 < r^2'. Later regions win; points "
                      "that no region claims get the first material.");
    prm.declare_entry("Constants",
                      "",
                      Anything(),
                      "Named constants for the layout expressions, e.g. "
                      "'r = 0.1, x0 = 0.5'. pi is always defined.");
    prm.declare_entry("Rheology",
                      "viscous",
                      Anything(),
                      "The law of each material, composed of creep mechanisms (at least "
                      "one: 'viscous', the 'Viscosity' with its power law and "
                      "temperature factor; 'diffusion' and 'dislocation', the creep "
                      "laws of 'Diffusion ...' and 'Dislocation ...'; several act in "
                      "parallel, their viscosities add harmonically), 'elastic' "
                      "(Maxwell viscoelasticity with the Jaumann rate; needs 'Shear "
                      "modulus') and 'plastic' (yield through an effective viscosity; "
                      "needs 'Yield stress'), joined by '+': e.g. 'matrix: viscous, layer: "
                      "viscous+elastic+plastic, mantle: diffusion+dislocation'. Forms as "
                      "for 'Density'.");
    prm.declare_entry("Shear modulus",
                      "",
                      Anything(),
                      "Shear modulus mu of the elastic materials (Pa), in the "
                      "forms of 'Density'; the relaxation time is eta / mu.");
    prm.declare_entry("Yield stress",
                      "",
                      Anything(),
                      "Cohesion C of the plastic materials (Pa): the yield "
                      "stress tau_y = C cos(phi) + p sin(phi) bounds the "
                      "second invariant sqrt(tau : tau / 2).");
    prm.declare_entry("Friction angle",
                      "0",
                      Anything(),
                      "Friction angle phi of the plastic materials (degrees); "
                      "0: von Mises, otherwise Drucker-Prager (plane-strain "
                      "form) with the pressure of the previous iteration.");
    prm.declare_entry("Softened yield stress",
                      "",
                      Anything(),
                      "Cohesion after strain softening (Pa); empty: no "
                      "softening. C falls linearly with the accumulated "
                      "plastic strain over 'Softening strain'.");
    prm.declare_entry("Softening strain",
                      "0",
                      Anything(),
                      "Accumulated plastic strain (dimensionless) over which "
                      "the cohesion falls to 'Softened yield stress'.");
    prm.declare_entry("Tensile strength",
                      "-1",
                      Anything(),
                      "Tension cut-off T (Pa): the largest principal stress "
                      "-p + |tau| of a plastic material cannot exceed T. "
                      "Negative: no cut-off.");
    prm.declare_entry("Stress exponent",
                      "1",
                      Anything(),
                      "Power-law exponent n of the viscosity, eta = eta0 "
                      "(eps_II / eps_ref)^(1/n - 1) (dimensionless); 1: linear.");
    prm.declare_entry("Reference strain rate", "1", Anything(), "eps_ref of the power law (1/s).");
    prm.declare_entry("Temperature factor",
                      "0",
                      Anything(),
                      "b in eta = eta0 exp(-b T) (1/K); 0: no temperature "
                      "dependence.");
    prm.declare_entry("Bulk viscosity",
                      "0",
                      Anything(),
                      "Bulk viscosity zeta of compressible materials (Pa s): "
                      "the continuity equation becomes div u + p / zeta = 0 "
                      "there. 0: incompressible. For a weak surrounding that "
                      "must not resist a change of volume (the extension "
                      "test of Moresi et al.).");
    prm.declare_entry("Diffusion prefactor",
                      "",
                      Anything(),
                      "A of the diffusion creep materials (Pa^-1 m^m / s), in "
                      "the forms of 'Density': the law edot = A tau d^(-m) "
                      "exp(-(E + p V) / (R T)) between the second invariants "
                      "edot = sqrt(D:D / 2) and tau = sqrt(tau:tau / 2), "
                      "i.e. eta = A^-1 d^m exp((E + p V) / (R T)) / 2. A "
                      "law measured in uniaxial tests converts as "
                      "A_II = 3^((n+1)/2) A / 2 (doc/rheology.md).");
    prm.declare_entry("Diffusion grain size exponent",
                      "0",
                      Anything(),
                      "m of diffusion creep (dimensionless, typically 2-3); "
                      "0: no grain size dependence.");
    prm.declare_entry("Diffusion activation energy",
                      "0",
                      Anything(),
                      "E of diffusion creep (J/mol).");
    prm.declare_entry("Diffusion activation volume",
                      "0",
                      Anything(),
                      "V of diffusion creep (m^3/mol); nonzero makes the law "
                      "depend on the pressure (nonlinear).");
    prm.declare_entry("Dislocation prefactor",
                      "",
                      Anything(),
                      "A of the dislocation creep materials (Pa^-n / s): edot "
                      "= A tau^n exp(-(E + p V) / (R T)) between the second "
                      "invariants, i.e. eta = A^(-1/n) edot^((1-n)/n) exp((E "
                      "+ p V) / (n R T)) / 2. Where edot = 0 (the first "
                      "iteration), the 'Reference strain rate' stands in.");
    prm.declare_entry("Dislocation stress exponent",
                      "1",
                      Anything(),
                      "n of dislocation creep (dimensionless, at least 1; "
                      "typically 3-3.5).");
    prm.declare_entry("Dislocation activation energy",
                      "0",
                      Anything(),
                      "E of dislocation creep (J/mol).");
    prm.declare_entry("Dislocation activation volume",
                      "0",
                      Anything(),
                      "V of dislocation creep (m^3/mol).");
    prm.declare_entry("Grain size",
                      "",
                      Anything(),
                      "d of the diffusion creep materials with a grain size "
                      "exponent (m).");
    prm.declare_entry("Gas constant",
                      "8.31446261815324",
                      Double(0),
                      "R of the creep laws (J/(mol K)); e.g. 1 for "
                      "nondimensional activation energies.");
    prm.declare_entry("Minimum viscosity",
                      "0",
                      Anything(),
                      "Lower bound on the effective viscosity (Pa s): one value "
                      "for all materials, one per material, or 'name: value' "
                      "entries (the others unbounded); 0: none.");
    prm.declare_entry("Maximum viscosity",
                      "0",
                      Anything(),
                      "Upper bound on the effective viscosity (Pa s), in the "
                      "forms of 'Minimum viscosity'; 0: none.");
    prm.declare_entry("Viscosity bounds",
                      "clip",
                      Selection("clip|smooth"),
                      "How the bounds act: 'clip' cuts the creep viscosity and "
                      "the yield viscosity at them (exact bounds, with kinks); "
                      "'smooth' maps the effective viscosity eta of the whole "
                      "law to eta_min + 1 / (1 / eta + 1 / eta_max), "
                      "differentiable, above eta_min and below eta_min + "
                      "eta_max, near eta between them.");
    prm.declare_entry("Stress update",
                      "exponential",
                      Selection("paper|exponential"),
                      "How the elastic stress is advanced over the elastic "
                      "time step: 'paper' is eq. (24)-(27) of Moresi et al. "
                      "(first order in dte); 'exponential' integrates the "
                      "Maxwell equation over dte with the stress rotated by "
                      "exp(dte W): exact when the strain rate D and the spin "
                      "W are constant and commute (relaxation, pure shear, "
                      "rigid rotation), first order in dte otherwise, e.g. "
                      "in simple shear (doc/method.md section 5.1).");
    prm.declare_entry("Elastic time step",
                      "0",
                      Double(0),
                      "dte of the elastic stress update (s), independent of "
                      "the advection step; when the advection step dt is "
                      "shorter, the stored stress moves by dt/dte towards "
                      "the new one (eq. 30). 0: dte = dt.");
    prm.declare_entry("Initial stress",
                      "",
                      Anything(),
                      "Initial deviatoric stress of the elastic materials "
                      "(Pa): expressions of x, y, (z) for the components xx; "
                      "yy; xy (2D) or xx; yy; zz; xy; xz; yz (3D), separated "
                      "by ';'. Empty: zero.");
    prm.declare_entry("Viscosity averaging",
                      "none",
                      Selection("none|arithmetic|harmonic|geometric"),
                      "How the viscosities at the integration points of a cell are combined "
                      "before assembly: 'none' keeps each point's value; the others use one "
                      "weighted mean per cell. Harmonic averaging makes high contrasts "
                      "robust (it is exact for layers in series) at the cost of smearing an "
                      "interface over one cell.");
    prm.leave_subsection();
  }

  void
  MaterialParameters::parse_parameters(dealii::ParameterHandler &prm,
                                       const Core::PrmReader    &reader,
                                       const unsigned int        dim)
  {
    prm.enter_subsection("Materials");
    names                            = Core::split_list(prm.get("Names"));
    const std::string density_text   = prm.get("Density");
    const std::string viscosity_text = prm.get("Viscosity");
    const std::string layout_text    = prm.get("Layout");
    const std::string constants_text = prm.get("Constants");
    averaging                        = parse_averaging(prm.get("Viscosity averaging"));
    const std::string                  rheology_text = prm.get("Rheology");
    std::map<std::string, std::string> text;
    for (const char *key : {"Shear modulus",
                            "Yield stress",
                            "Friction angle",
                            "Softened yield stress",
                            "Softening strain",
                            "Tensile strength",
                            "Stress exponent",
                            "Reference strain rate",
                            "Temperature factor",
                            "Bulk viscosity",
                            "Diffusion prefactor",
                            "Diffusion grain size exponent",
                            "Diffusion activation energy",
                            "Diffusion activation volume",
                            "Dislocation prefactor",
                            "Dislocation stress exponent",
                            "Dislocation activation energy",
                            "Dislocation activation volume",
                            "Grain size",
                            "Minimum viscosity",
                            "Maximum viscosity"})
      text[key] = prm.get(key);
    bounds_form       = parse_bounds_form(prm.get("Viscosity bounds"));
    gas_constant      = prm.get_double("Gas constant");
    stress_update     = parse_stress_update(prm.get("Stress update"));
    elastic_time_step = prm.get_double("Elastic time step");
    initial_stress    = prm.get("Initial stress");
    prm.leave_subsection();

    this->dim = dim;
    constants = Core::parse_constants(constants_text, reader, "Materials/Constants");

    std::set<std::string> seen;
    for (const auto &n : names)
    {
      const bool valid =
        !n.empty() &&
        std::all_of(n.begin(),
                    n.end(),
                    [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
      if (!valid)
        Core::throw_input_error(reader,
                                "Materials/Names",
                                "'" + n +
                                  "' is not a valid material name (letters, "
                                  "digits and '_')");
      if (!seen.insert(n).second)
        Core::throw_input_error(reader, "Materials/Names", "names material '" + n + "' twice");
    }

    parse_property("Density", density_text, reader, density, density_expression);
    parse_property("Viscosity", viscosity_text, reader, viscosity, viscosity_expression);

    parse_rheology(rheology_text, text, reader);

    layout.clear();
    for (const auto &region : Core::split_list(layout_text, ';'))
    {
      if (region.empty())
        continue;
      const auto colon = region.find(':');
      if (colon == std::string::npos)
        Core::throw_input_error(reader,
                                "Materials/Layout",
                                "region '" + region + "' needs the form 'name: condition'");
      std::string name = region.substr(0, colon);
      name.erase(0, name.find_first_not_of(' '));
      name.erase(name.find_last_not_of(' ') + 1);
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end())
        Core::throw_input_error(reader,
                                "Materials/Layout",
                                "names an unknown material '" + name + "'" +
                                  Core::did_you_mean(name, names));
      const std::string condition = region.substr(colon + 1);
      if (const auto comma = Core::find_top_level(condition, ','); comma != std::string::npos)
      {
        // "sphere: (cond), y > 0.85" would claim y > 0.85 only.
        const auto trim = [](const std::string &t)
        {
          const auto first = t.find_first_not_of(' ');
          return first == std::string::npos ? std::string() :
                                              t.substr(first, t.find_last_not_of(' ') - first + 1);
        };
        const std::string before = trim(condition.substr(0, comma));
        const std::string after  = trim(condition.substr(comma + 1));
        const bool        named  = after.find(':') != std::string::npos;
        Core::throw_input_error(
          reader,
          "Materials/Layout",
          "region '" + Core::abbreviate(name + ": " + trim(condition), 80) +
            "' has a ',' outside parentheses, and muparser would keep only the "
            "condition after it ('" +
            Core::abbreviate(after, 40) + "'); use ';' to separate regions" +
            (named ? std::string() :
                     " ('" + Core::abbreviate(name + ": " + before, 40) + "; " +
                       Core::abbreviate(name + ": " + after, 40) + "')") +
            ", or join conditions with && or ||");
      }
      layout.emplace_back(static_cast<unsigned int>(it - names.begin()), condition);
    }
  }
} // namespace strata::Rheology

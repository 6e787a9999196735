#include <strata/core/named_list.h>
#include <strata/core/nearest_name.h>
#include <strata/rheology/material_parameters.h>

#include <algorithm>
#include <cctype>
#include <set>

namespace strata::Rheology
{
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
                      "'name: value' entries.");
    prm.declare_entry("Viscosity",
                      "1",
                      Anything(),
                      "Shear viscosity of each material (Pa s), in the same "
                      "forms as 'Density'.");
    prm.declare_entry(
      "Layout",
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
    prm.declare_entry(
      "Viscosity averaging",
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
                                       const Core::PrmReader    &reader)
  {
    prm.enter_subsection("Materials");
    names = Core::split_list(prm.get("Names"));
    const std::string density_text   = prm.get("Density");
    const std::string viscosity_text = prm.get("Viscosity");
    const std::string layout_text    = prm.get("Layout");
    const std::string constants_text = prm.get("Constants");
    averaging = parse_averaging(prm.get("Viscosity averaging"));
    prm.leave_subsection();

    std::set<std::string> seen;
    for (const auto &n : names)
      {
        const bool valid =
          !n.empty() && std::all_of(n.begin(), n.end(), [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
          });
        if (!valid)
          Core::throw_input_error(reader,
                                  "Materials/Names",
                                  "'" + n +
                                    "' is not a valid material name (letters, "
                                    "digits and '_')");
        if (!seen.insert(n).second)
          Core::throw_input_error(reader,
                                  "Materials/Names",
                                  "names material '" + n + "' twice");
      }

    density =
      Core::parse_material_values(density_text, names, reader, "Materials/Density");
    viscosity = Core::parse_material_values(viscosity_text,
                                            names,
                                            reader,
                                            "Materials/Viscosity");
    for (unsigned int m = 0; m < names.size(); ++m)
      if (!(viscosity[m] > 0))
        Core::throw_input_error(reader,
                                "Materials/Viscosity",
                                "must be positive (material '" + names[m] +
                                  "' has " + Core::format_number(viscosity[m]) +
                                  ")");

    layout.clear();
    for (const auto &region : Core::split_list(layout_text, ';'))
      {
        if (region.empty())
          continue;
        const auto colon = region.find(':');
        if (colon == std::string::npos)
          Core::throw_input_error(reader,
                                  "Materials/Layout",
                                  "region '" + region +
                                    "' needs the form 'name: condition'");
        std::string name = region.substr(0, colon);
        name.erase(0, name.find_first_not_of(' '));
        name.erase(name.find_last_not_of(' ') + 1);
        const auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end())
          Core::throw_input_error(reader,
                                  "Materials/Layout",
                                  "names an unknown material '" + name + "'" +
                                    Core::did_you_mean(name, names));
        layout.emplace_back(static_cast<unsigned int>(it - names.begin()),
                            region.substr(colon + 1));
      }

    constants.clear();
    for (const auto &item : Core::split_list(constants_text))
      {
        const auto eq = item.find('=');
        if (eq == std::string::npos)
          Core::throw_input_error(reader,
                                  "Materials/Constants",
                                  "entry '" + item + "' needs the form 'name = value'");
        std::string name = item.substr(0, eq);
        name.erase(name.find_last_not_of(' ') + 1);
        constants.emplace_back(name,
                               Core::parse_number(item.substr(eq + 1),
                                                  reader,
                                                  "Materials/Constants"));
      }
  }
} // namespace strata::Rheology

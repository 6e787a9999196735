#include <algorithm>
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/core/nearest_name.h>
#include <strata/scenes/timed_changes.h>

namespace strata::Scenes
{
  namespace
  {
    const std::string path = "Timed changes/Changes";

    /** The entry names of subsection Materials. */
    std::vector<std::string>
    material_entries(dealii::ParameterHandler &prm)
    {
      std::ostringstream out;
      prm.print_parameters(out, dealii::ParameterHandler::ShortPRM);
      std::istringstream       in(out.str());
      std::vector<std::string> names;
      std::string              line;
      bool                     inside = false;
      while (std::getline(in, line))
      {
        const auto first = line.find_first_not_of(' ');
        if (first == std::string::npos)
          continue;
        line = line.substr(first);
        if (line.rfind("subsection ", 0) == 0)
          inside = line.substr(11) == "Materials";
        else if (line == "end")
          inside = false;
        else if (inside && line.rfind("set ", 0) == 0)
        {
          auto name = line.substr(4, line.find('=') - 4);
          name.erase(name.find_last_not_of(' ') + 1);
          names.push_back(name);
        }
      }
      return names;
    }
  } // namespace

  void
  TimedChangesParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Timed changes");
    prm.declare_entry("Changes",
                      "",
                      dealii::Patterns::Anything(),
                      "Material parameters that change during the run: entries 'TIME: "
                      "Materials/Name = value' separated by '|', e.g. '0.3: Materials/Density "
                      "= fluid: 0, crystal: -0.5 | 0.6: Materials/Viscosity = 1, 1e3'. At the "
                      "first step at or after TIME (the time step is shortened to land on it) "
                      "the value replaces the one in force; changes apply in order of time "
                      "and accumulate. Any entry of subsection Materials may change except "
                      "Names, Layout, Rheology, Initial stress, Constants, Elastic time step "
                      "and Viscosity averaging. Checked at the start.");
    prm.leave_subsection();
  }

  void
  TimedChangesParameters::parse_parameters(dealii::ParameterHandler           &prm,
                                           const Core::PrmReader              &reader,
                                           const Rheology::MaterialParameters &initial)
  {
    prm.enter_subsection("Timed changes");
    const std::string text = prm.get("Changes");
    prm.leave_subsection();
    changes.clear();
    if (text.find_first_not_of(" \t") == std::string::npos)
      return;

    struct Entry
    {
      double      time;
      std::string name, value, text;
    };
    std::vector<Entry>             entries;
    const auto                     names = material_entries(prm);
    const std::vector<std::string> fixed{"Names",
                                         "Layout",
                                         "Rheology",
                                         "Initial stress",
                                         "Elastic time step",
                                         "Viscosity averaging",
                                         "Constants"};
    for (const auto &item : Core::split_list(text, '|'))
    {
      const auto colon = item.find(':');
      const auto eq    = item.find('=');
      if (colon == std::string::npos || eq == std::string::npos || eq < colon)
        Core::throw_input_error(reader,
                                path,
                                "has '" + item + "'; expected 'TIME: Materials/Name = value'");
      Entry e;
      e.time             = Core::parse_number(item.substr(0, colon), reader, path);
      e.text             = item;
      std::string target = item.substr(colon + 1, eq - colon - 1);
      target.erase(0, target.find_first_not_of(' '));
      target.erase(target.find_last_not_of(' ') + 1);
      if (target.rfind("Materials/", 0) != 0)
        Core::throw_input_error(reader,
                                path,
                                "changes '" + target +
                                  "'; only entries of subsection Materials can change "
                                  "in time (e.g. 'Materials/Density')");
      e.name = target.substr(10);
      if (std::find(names.begin(), names.end(), e.name) == names.end())
        Core::throw_input_error(reader,
                                path,
                                "changes 'Materials/" + e.name + "', which does not exist" +
                                  Core::did_you_mean(e.name, names));
      if (std::find(fixed.begin(), fixed.end(), e.name) != fixed.end())
        Core::throw_input_error(reader,
                                path,
                                "changes 'Materials/" + e.name +
                                  "', which is fixed for the run (it decides which "
                                  "materials exist, where, what history they carry, or "
                                  "how the steps are taken)");
      e.value = item.substr(eq + 1);
      e.value.erase(0, e.value.find_first_not_of(' '));
      e.value.erase(e.value.find_last_not_of(' ') + 1);
      if (e.time < 0)
        Core::throw_input_error(reader, path, "has the negative time in '" + item + "'");
      entries.push_back(e);
    }
    std::stable_sort(entries.begin(),
                     entries.end(),
                     [](const auto &a, const auto &b) { return a.time < b.time; });

    // Apply the changes one after the other to the handler, parse the
    // materials after each, and put the original values back.
    std::vector<std::pair<std::string, std::string>> originals;
    prm.enter_subsection("Materials");
    for (const auto &e : entries)
      originals.emplace_back(e.name, prm.get(e.name));
    prm.leave_subsection();
    const auto restore = [&]()
    {
      prm.enter_subsection("Materials");
      for (auto o = originals.rbegin(); o != originals.rend(); ++o)
        prm.set(o->first, o->second);
      prm.leave_subsection();
    };
    try
    {
      for (const auto &e : entries)
      {
        prm.enter_subsection("Materials");
        try
        {
          prm.set(e.name, e.value);
        }
        catch (const dealii::ExceptionBase &)
        {
          prm.leave_subsection();
          Core::throw_input_error(reader,
                                  path,
                                  "gives 'Materials/" + e.name + "' the value '" + e.value +
                                    "', which does not match its pattern");
        }
        prm.leave_subsection();
        TimedChange c;
        c.time = e.time;
        c.text = e.text;
        try
        {
          c.materials.parse_parameters(prm, reader, initial.dim);
        }
        catch (const Core::InputError &error)
        {
          throw Core::InputError(reader.where(path) + ": the change '" + e.text +
                                 "' makes the materials invalid: " + error.what());
        }
        const auto &m = c.materials;
        bool        same_kinds =
          m.elastic == initial.elastic && m.plastic == initial.plastic &&
          m.expressions_depend_on_solution() == initial.expressions_depend_on_solution();
        for (unsigned int i = 0; i < m.bulk_viscosity.size(); ++i)
          same_kinds = same_kinds && (m.bulk_viscosity[i] > 0) == (initial.bulk_viscosity[i] > 0);
        if (!same_kinds)
          Core::throw_input_error(reader,
                                  path,
                                  "the change '" + e.text +
                                    "' would change which materials are elastic, "
                                    "plastic or compressible, or whether a property "
                                    "expression reads p or edot (a nonlinear law), which "
                                    "is fixed for the run");
        changes.push_back(std::move(c));
      }
    }
    catch (...)
    {
      restore();
      throw;
    }
    restore();
  }
} // namespace strata::Scenes

#include <sstream>
#include <strata/core/named_list.h>
#include <strata/postprocess/postprocess_parameters.h>

namespace strata::Postprocess
{
  void
  PostprocessParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Postprocess");
    prm.declare_entry("Write nodal velocity",
                      "false",
                      dealii::Patterns::Bool(),
                      "Write nodal_velocity.csv into the output folder at the "
                      "first step: the velocity at every velocity node "
                      "(m/s), to be the reference of other runs.");
    prm.declare_entry("Reference nodal velocity",
                      "",
                      dealii::Patterns::Anything(),
                      "A nodal_velocity.csv of another run whose mesh contains "
                      "every velocity node of this one (e.g. four times finer). "
                      "Every step, statistics.csv then gets velocity_error = "
                      "sqrt(sum |V - v|^2 / sum |V|^2) over the nodes "
                      "(Moresi et al. 2003, eq. 16). Relative to the working "
                      "directory.");
    prm.declare_entry("Tracer names",
                      "",
                      dealii::Patterns::Anything(),
                      "Names of material points followed through the run, e.g. "
                      "'a, b, c'. Every step, tracers.csv in the output folder "
                      "gets each tracer's position, displacement and, with "
                      "particles that carry them, the stress (its second "
                      "invariant and components, Pa), plastic strain and yield "
                      "flag of the particle nearest to it in its cell. Tracers "
                      "move with the velocity like the particles (same "
                      "scheme) but are not integration points.");
    prm.declare_entry("Tracer points",
                      "",
                      dealii::Patterns::Anything(),
                      "Initial positions of the tracers, one point per name, "
                      "points separated by ';' and coordinates by ',', e.g. "
                      "'0.6, 0.5; 1.5, 0.5; 2.4, 0.5' (length units).");
    prm.leave_subsection();
  }

  void
  PostprocessParameters::parse_parameters(dealii::ParameterHandler &prm,
                                          const Core::PrmReader    &reader,
                                          const unsigned int        dim)
  {
    prm.enter_subsection("Postprocess");
    write_nodal_velocity     = prm.get_bool("Write nodal velocity");
    reference_nodal_velocity = prm.get("Reference nodal velocity");
    tracer_names             = Core::split_list(prm.get("Tracer names"));
    const std::string points = prm.get("Tracer points");
    prm.leave_subsection();

    tracer_points.clear();
    std::vector<std::string> groups;
    {
      std::istringstream in(points);
      std::string        group;
      while (std::getline(in, group, ';'))
        if (group.find_first_not_of(" \t") != std::string::npos)
          groups.push_back(group);
    }
    for (const auto &g : groups)
    {
      std::vector<double> x;
      for (const auto &word : Core::split_list(g))
      {
        std::size_t used = 0;
        double      v    = 0;
        try
        {
          v = std::stod(word, &used);
        }
        catch (const std::exception &)
        {
          used = 0;
        }
        if (used != word.size())
          Core::throw_input_error(reader,
                                  "Postprocess/Tracer points",
                                  "has '" + word + "', which is not a number");
        x.push_back(v);
      }
      if (x.size() != dim)
        Core::throw_input_error(reader,
                                "Postprocess/Tracer points",
                                "has the point '" + g + "' with " + std::to_string(x.size()) +
                                  " coordinates; expected " + std::to_string(dim) + " (Dimension)");
      tracer_points.push_back(x);
    }
    if (tracer_points.size() != tracer_names.size())
      Core::throw_input_error(reader,
                              "Postprocess/Tracer points",
                              "gives " + std::to_string(tracer_points.size()) + " point(s) for " +
                                std::to_string(tracer_names.size()) +
                                " name(s) in 'Postprocess/Tracer names'; give one point "
                                "per name");
  }
} // namespace strata::Postprocess

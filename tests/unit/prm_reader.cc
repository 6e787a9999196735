// The prm reader names the file, line and parameter of every mistake and
// suggests the nearest valid name.

#include "check.h"

#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/core/nearest_name.h>
#include <strata/core/prm_reader.h>

using namespace strata;
using namespace strata::test;

namespace
{
  void
  declare(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Dimension", "2", dealii::Patterns::Integer(2, 3), "");
    prm.enter_subsection("Geometry");
    prm.declare_entry("Global refinement", "4", dealii::Patterns::Integer(0), "");
    prm.declare_entry("Box extent", "1", dealii::Patterns::Anything(), "");
    prm.leave_subsection();
    prm.enter_subsection("Discretization");
    prm.declare_entry("Stokes element",
                      "Q2-P1disc",
                      dealii::Patterns::Selection("Q1-P0|Q2-P1disc"),
                      "");
    prm.leave_subsection();
  }

  /** The message of the InputError that parsing @p text throws, or "". */
  std::string
  error_of(const std::string &text, const std::string &override_text = "")
  {
    dealii::ParameterHandler prm;
    declare(prm);
    Core::PrmReader reader(prm);
    try
    {
      reader.parse_string(text, "scene.prm");
      if (!override_text.empty())
        reader.apply_override(override_text);
    }
    catch (const Core::InputError &e)
    {
      return e.what();
    }
    return "";
  }

  void
  expect(const std::string &what, const std::string &message, const std::string &part)
  {
    const bool ok = message.find(part) != std::string::npos;
    check_true(what + ": '" + message + "' contains '" + part + "'", ok);
  }
} // namespace

int
main()
{
  // Misspelt parameter, with line number and suggestion.
  auto m = error_of("subsection Geometry\n  set Global refinment = 3\nend\n");
  expect("misspelt parameter", m, "scene.prm:2:");
  expect("misspelt parameter", m, "did you mean 'Global refinement'");

  // Parameter in the wrong subsection.
  m = error_of("set Global refinement = 3\n");
  expect("wrong subsection", m, "subsection 'Geometry'");

  // Unknown subsection with suggestion.
  m = error_of("subsection Geometri\nend\n");
  expect("misspelt subsection", m, "scene.prm:1:");
  expect("misspelt subsection", m, "did you mean 'Geometry'");

  // Value that does not match the pattern; selection suggestion.
  m = error_of("subsection Discretization\n set Stokes element = Q2-P1\nend\n");
  expect("bad selection", m, "scene.prm:2:");
  expect("bad selection", m, "did you mean 'Q2-P1disc'");
  m = error_of("subsection Geometry\n set Global refinement = four\nend\n");
  expect("bad integer", m, "invalid value 'four'");
  expect("bad integer", m, "Integer");

  // Structure errors.
  m = error_of("subsection Geometry\n set Global refinement = 3\n");
  expect("missing end", m, "not closed with 'end'");
  m = error_of("end\n");
  expect("stray end", m, "without a matching");
  m = error_of("Dimension = 2\n");
  expect("unparsable line", m, "cannot parse");
  m = error_of("set Dimension = 2\nset Dimension = 3\n");
  expect("set twice", m, "already set on line 1");

  // Overrides.
  m = error_of("", "Geometry/Global refinemnt=3");
  expect("misspelt override", m, "did you mean 'Global refinement'");
  m = error_of("", "Geometri/Global refinement=3");
  expect("override subsection", m, "did you mean 'Geometry'");
  check_true("valid override accepted",
             error_of("set Dimension = 3\n", "Geometry/Global refinement=5").empty());

  // Missing file.
  {
    dealii::ParameterHandler prm;
    declare(prm);
    Core::PrmReader reader(prm);
    std::string     message;
    try
    {
      reader.parse_file("/nonexistent/scene.prm");
    }
    catch (const Core::InputError &e)
    {
      message = e.what();
    }
    expect("missing file", message, "cannot open the parameter file");
  }

  // Origins for later messages, and defaults versus changes.
  {
    dealii::ParameterHandler prm;
    declare(prm);
    Core::PrmReader reader(prm);
    reader.parse_string("\n\nsubsection Geometry\n set Box extent = 1\n"
                        " set Global refinement = 6\nend\n",
                        "scene.prm");
    expect("origin", reader.where("Geometry/Global refinement"), "scene.prm:5:");
    check_true("default value is not a change", !reader.is_changed("Geometry/Box extent"));
    check_true("changed value", reader.is_changed("Geometry/Global refinement"));

    // Named per-material lists.
    const std::vector<std::string> names{"fluid", "block"};
    const auto                     v =
      Core::parse_material_values("block: 3, fluid: 1", names, reader, "Geometry/Box extent");
    check_near("named list fluid", v[0], 1, 0);
    check_near("named list block", v[1], 3, 0);
    std::string message;
    try
    {
      Core::parse_material_values("blok: 3", names, reader, "Geometry/Box extent");
    }
    catch (const Core::InputError &e)
    {
      message = e.what();
    }
    expect("unknown material", message, "did you mean 'block'");
    message.clear();
    try
    {
      Core::parse_material_values("1, 2, 3", names, reader, "Geometry/Box extent");
    }
    catch (const Core::InputError &e)
    {
      message = e.what();
    }
    expect("wrong count", message, "3 values for 2 materials");
  }

  check_near("edit distance", Core::edit_distance("Viscosity", "viscocity"), 1, 0);
  check_true("no suggestion for unrelated names",
             Core::nearest_name("Temperature", {"Density", "Names"}).empty());
  return summary();
}

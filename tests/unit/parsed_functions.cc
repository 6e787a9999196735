// Every failure of the expression parser is an InputError naming the
// parameter: deal.II's ExcParseError, muparser's own mu::ParserError
// (thrown past deal.II for an invalid constant name, which ended in
// 'terminate called' before), a ',' outside parentheses (muparser keeps only
// the last of "a, b"), and a condition that is NaN over the box.

#include "check.h"

#include <deal.II/base/parameter_handler.h>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/core/parsed_function.h>
#include <strata/core/prm_reader.h>

using namespace strata;
using namespace strata::test;

namespace
{
  /** The message of the InputError that building @p expression throws. */
  std::string
  error_of(const std::string                                 &expression,
           const std::vector<std::pair<std::string, double>> &constants,
           const Core::PrmReader                             &reader,
           const bool                                         check_box = false)
  {
    try
    {
      const dealii::Point<2> lower(0, 0), upper(1, 1), centre(0.5, 0.5);
      const auto             f =
        Core::make_parsed_function<2>(expression, 1, constants, reader, "Materials/Layout", centre);
      if (check_box)
        Core::check_finite_over_box<2>(*f, expression, lower, upper, reader, "Materials/Layout");
    }
    catch (const Core::InputError &e)
    {
      return e.what();
    }
    catch (...)
    {
      return "(another exception)";
    }
    return "";
  }

  void
  expect(const std::string &what, const std::string &message, const std::string &part)
  {
    check_true(what + ": '" + message.substr(0, 160) + "' contains '" + part + "'",
               message.find(part) != std::string::npos);
  }
} // namespace

int
main()
{
  dealii::ParameterHandler prm;
  prm.enter_subsection("Materials");
  prm.declare_entry("Layout", "", dealii::Patterns::Anything(), "");
  prm.declare_entry("Constants", "", dealii::Patterns::Anything(), "");
  prm.leave_subsection();
  Core::PrmReader reader(prm);
  reader.parse_string("subsection Materials\n  set Layout = a: x < r\nend\n", "scene.prm");

  // Constants that reach muparser unchecked (parse_constants refuses them
  // first; this is the parser's own guard).
  for (const std::string &name :
       std::vector<std::string>{"x", "1x", "a-b", "\xc3\xa9paisseur", std::string(100000, 'a')})
  {
    const auto m = error_of("x < 0.5", {{name, 1.}}, reader);
    expect("constant '" + name.substr(0, 12) + "'", m, "scene.prm:2: 'Materials/Layout'");
    expect("constant '" + name.substr(0, 12) + "'", m, "cannot evaluate");
    check_true("constant '" + name.substr(0, 12) + "': the message is short (" +
                 std::to_string(m.size()) + " characters)",
               m.size() < 1000);
  }
  // A syntax error (deal.II's ExcParseError) as before.
  expect("syntax error", error_of("x <* 0.5", {}, reader), "cannot evaluate");
  // 'a, b' keeps b only.
  expect("comma", error_of("x < 0.5, y > 0.5", {}, reader), "',' outside parentheses");
  check_true("a comma inside parentheses is fine", error_of("min(x, y) < 0.5", {}, reader).empty());
  // NaN conditions over the box, also where the probe (the centre) is fine.
  expect("0/0", error_of("0/0", {}, reader, true), "is NaN at (0, 0)");
  expect("NaN away from the centre",
         error_of("sqrt(y - 0.25)", {}, reader, true),
         "is NaN at (0, 0)");
  check_true("a comparison with NaN is a number (0)",
             error_of("sqrt(y - 0.25) > 0.1", {}, reader, true).empty());
  expect("infinite", error_of("1 / x", {}, reader, true), "is infinite at (0, 0)");

  // parse_constants() checks the names itself.
  for (const std::string &text : std::vector<std::string>{"x = 1",
                                                          "1x = 0.5",
                                                          "a-b = 1",
                                                          "\xc3\xa9 = 1",
                                                          "sin = 1",
                                                          "r = 1, r = 2"})
  {
    std::string m;
    try
    {
      Core::parse_constants(text, reader, "Materials/Constants");
    }
    catch (const Core::InputError &e)
    {
      m = e.what();
    }
    expect("parse_constants '" + text + "'", m, "'Materials/Constants'");
  }
  check_true("valid constants",
             Core::parse_constants("r = 0.1, x0 = 0.5, _a1 = 2, e = 1e-3",
                                   reader,
                                   "Materials/Constants")
                 .size() == 4);
  return summary();
}

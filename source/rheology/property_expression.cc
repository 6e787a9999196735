#include <cmath>
#include <muParser.h>
#include <stdexcept>
#include <strata/rheology/property_expression.h>

namespace strata::Rheology
{
  struct PropertyExpression::Parser
  {
    PropertyPoint            variables;
    mu::Parser               parser;
    std::vector<std::string> used;
  };

  PropertyExpression::PropertyExpression(
    const std::string                                 &text,
    const unsigned int                                 dim,
    const std::vector<std::pair<std::string, double>> &constants)
      : expression(text)
      , parser(std::make_unique<Parser>())
  {
    auto       &v       = parser->variables;
    mu::Parser &p       = parser->parser;
    std::string allowed = dim == 3 ? "x, y, z" : "x, y";
    allowed += ", t, T, p, edot";
    try
    {
      p.DefineVar("x", &v.x);
      p.DefineVar("y", &v.y);
      if (dim == 3)
        p.DefineVar("z", &v.z);
      p.DefineVar("t", &v.t);
      p.DefineVar("T", &v.T);
      p.DefineVar("p", &v.p);
      p.DefineVar("edot", &v.edot);
      p.DefineConst("pi", M_PI);
      // The functions deal.II's FunctionParser adds to muparser's, so that
      // a property reads like the other expressions of a prm.
      using Unary  = double (*)(double);
      using Binary = double (*)(double, double);
      p.DefineFun("pow", static_cast<Binary>(std::pow));
      p.DefineFun("atan2", static_cast<Binary>(std::atan2));
      for (const auto &[name, f] : {std::pair{"floor", static_cast<Unary>(std::floor)},
                                    std::pair{"ceil", static_cast<Unary>(std::ceil)},
                                    std::pair{"erf", static_cast<Unary>(std::erf)},
                                    std::pair{"erfc", static_cast<Unary>(std::erfc)}})
        p.DefineFun(name, f);
      p.DefineFun(
        "if",
        +[](double condition, double a, double b) { return condition != 0 ? a : b; });
      for (const auto &[name, value] : constants)
        p.DefineConst(name, value);
      p.SetExpr(text);
      for (const auto &[name, pointer] : p.GetUsedVar())
        parser->used.push_back(name);
      // The first evaluation parses the whole expression (muparser defers
      // some syntax errors to it); later ones cannot fail.
      (void)p.Eval();
    }
    catch (const mu::Parser::exception_type &e)
    {
      throw std::invalid_argument("cannot evaluate '" + text + "': " + e.GetMsg() +
                                  " (the variables are " + allowed +
                                  ", with the 'Materials/Constants')");
    }
  }

  PropertyExpression::~PropertyExpression()                              = default;
  PropertyExpression::PropertyExpression(PropertyExpression &&) noexcept = default;
  PropertyExpression &
  PropertyExpression::operator=(PropertyExpression &&) noexcept = default;

  double
  PropertyExpression::value(const PropertyPoint &point) const
  {
    parser->variables = point;
    return parser->parser.Eval();
  }

  bool
  PropertyExpression::uses(const std::string &name) const
  {
    for (const auto &u : parser->used)
      if (u == name)
        return true;
    return false;
  }
} // namespace strata::Rheology

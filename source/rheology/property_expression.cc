#include <cmath>
#include <muParser.h>
#include <stdexcept>
#include <strata/rheology/property_expression.h>

namespace strata::Rheology
{
  namespace
  {
    // The functions deal.II's FunctionParser adds to muparser's, so that a
    // property reads like the other expressions of a prm.
    double
    pow_function(const double a, const double b)
    {
      return std::pow(a, b);
    }
    double
    if_function(const double condition, const double a, const double b)
    {
      return condition != 0 ? a : b;
    }
    double
    atan2_function(const double a, const double b)
    {
      return std::atan2(a, b);
    }
    double
    floor_function(const double a)
    {
      return std::floor(a);
    }
    double
    ceil_function(const double a)
    {
      return std::ceil(a);
    }
    double
    erf_function(const double a)
    {
      return std::erf(a);
    }
    double
    erfc_function(const double a)
    {
      return std::erfc(a);
    }
  } // namespace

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
      p.DefineFun("pow", pow_function);
      p.DefineFun("if", if_function);
      p.DefineFun("atan2", atan2_function);
      p.DefineFun("floor", floor_function);
      p.DefineFun("ceil", ceil_function);
      p.DefineFun("erf", erf_function);
      p.DefineFun("erfc", erfc_function);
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

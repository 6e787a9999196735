#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace strata::Rheology
{
  /** What a material property expression may depend on, at one point. */
  struct PropertyPoint
  {
    /** Position (unused coordinates 0). */
    double x = 0, y = 0, z = 0;
    double t = 0;
    /** Temperature. */
    double T = 0;
    /** Pressure, positive in compression. */
    double p = 0;
    /** Second invariant of the deviatoric strain rate, sqrt(D:D / 2). */
    double edot = 0;
  };

  /**
   * A material property (a density, a viscosity) given as a muparser
   * expression of x, y, (z in 3D), t, T, p and edot and of named constants,
   * with the functions of the other expressions of a prm (pow, if, atan2,
   * floor, ceil, erf, erfc beside muparser's own). Pointwise: no mesh.
   * Not thread-safe (one parser with its variables); the assembly of a rank
   * is serial.
   */
  class PropertyExpression
  {
  public:
    /**
     * Compile @p expression. Throws std::invalid_argument with muparser's
     * message and the variables allowed (for @p dim) if it does not parse or
     * names an unknown variable; the caller adds the parameter's name.
     */
    PropertyExpression(const std::string                                 &expression,
                       unsigned int                                       dim,
                       const std::vector<std::pair<std::string, double>> &constants);
    ~PropertyExpression();
    PropertyExpression(PropertyExpression &&) noexcept;
    PropertyExpression &
    operator=(PropertyExpression &&) noexcept;

    double
    value(const PropertyPoint &point) const;

    /** Whether the expression reads the variable @p name (x, T, p, edot...). */
    bool
    uses(const std::string &name) const;

    /** Whether it depends on the solution (p or edot): a nonlinear law. */
    bool
    depends_on_solution() const
    {
      return uses("p") || uses("edot");
    }

    const std::string &
    text() const
    {
      return expression;
    }

  private:
    struct Parser;
    std::string             expression;
    std::unique_ptr<Parser> parser;
  };
} // namespace strata::Rheology

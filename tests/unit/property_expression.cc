// Material properties as expressions, without a mesh: the variables and
// functions of a PropertyExpression, what it depends on, its errors, and
// CompositeMaterials evaluating density and viscosity expressions per point
// (the power law written as an expression equals the built-in one).

#include "check.h"

#include <cmath>
#include <stdexcept>
#include <strata/rheology/composite_materials.h>
#include <strata/rheology/property_expression.h>

using namespace strata;
using namespace strata::Rheology;
using namespace strata::test;

namespace
{
  bool
  refused(const std::string &text, const unsigned int dim, const std::string &message)
  {
    try
    {
      PropertyExpression e(text, dim, {});
      (void)e.value(PropertyPoint());
    }
    catch (const std::invalid_argument &error)
    {
      return std::string(error.what()).find(message) != std::string::npos;
    }
    return false;
  }

  /** One viscous material with every per-material list filled. */
  MaterialParameters
  one_material(const std::string &density, const std::string &viscosity)
  {
    MaterialParameters p;
    p.names                 = {"rock"};
    p.density               = {density.empty() ? 3300. : std::nan("")};
    p.viscosity             = {viscosity.empty() ? 1e21 : std::nan("")};
    p.density_expression    = {density};
    p.viscosity_expression  = {viscosity};
    p.elastic               = {false};
    p.plastic               = {false};
    p.shear_modulus         = {0.};
    p.yield                 = {YieldParameters()};
    p.stress_exponent       = {1.};
    p.reference_strain_rate = {1.};
    p.temperature_factor    = {0.};
    p.bulk_viscosity        = {0.};
    p.constants             = {{"rho0", 3300.}, {"eta0", 1e21}};
    return p;
  }

  MaterialInputs<2>
  one_point(const double x, const double y, const double e_xy, const double pressure)
  {
    MaterialInputs<2> in;
    in.position = {dealii::Point<2>(x, y)};
    in.material = {0};
    dealii::SymmetricTensor<2, 2> D;
    D[0][1]        = e_xy;
    in.strain_rate = {D};
    in.spin        = {dealii::Tensor<2, 2>()};
    in.pressure    = {pressure};
    in.history     = {nullptr};
    in.time        = 2.;
    return in;
  }
} // namespace

int
main()
{
  const std::vector<std::pair<std::string, double>> constants{{"B", 0.5}};
  PropertyPoint                                     point;
  point.x    = 0.25;
  point.y    = 0.5;
  point.z    = 2;
  point.t    = 3;
  point.T    = 1000;
  point.p    = 1e8;
  point.edot = 1e-15;

  const PropertyExpression all("x + 10 * y + 100 * t + T + p + edot * 1e15", 2, constants);
  check_relative("every variable reaches the expression",
                 all.value(point),
                 0.25 + 5 + 300 + 1000 + 1e8 + 1,
                 1e-15);
  check_true("it depends on the solution (p, edot)", all.depends_on_solution());
  const PropertyExpression smooth("exp(2 * B * y) * pow(2, 3) + if(x < 0.5, 1, 2)", 2, constants);
  check_relative("constants and the functions pow and if",
                 smooth.value(point),
                 std::exp(0.5) * 8 + 1,
                 1e-15);
  check_true("a function of x and y only does not depend on the solution",
             !smooth.depends_on_solution() && smooth.uses("y") && !smooth.uses("T"));
  const PropertyExpression depth("z", 3, {});
  check_near("z in 3D", depth.value(point), 2, 0);
  check_true("z is unknown in 2D", refused("1 + z", 2, "x, y, t, T, p, edot"));
  check_true("an unknown name is refused with the variables",
             refused("exp(q * y)", 3, "x, y, z, t, T, p, edot"));
  check_true("a syntax error is refused", refused("1 +* y", 2, "cannot evaluate"));

  // CompositeMaterials: the expressions at the points, with the strain
  // rate invariant of the deviatoric strain rate and the pressure.
  {
    const CompositeMaterials<2> m(one_material("rho0 * (1 - 1e-5 * (y - 0.5))",
                                               "eta0 * (1 + p / 1e9)"),
                                  HistorySlots());
    check_true("an expression of p makes the law nonlinear", m.is_nonlinear());
    MaterialOutputs<2> out;
    m.evaluate(one_point(0.3, 0.7, 1e-15, 2e8), out);
    check_relative("density expression at the point", out.density[0], 3300 * (1 - 2e-6), 1e-14);
    check_relative("viscosity expression of the pressure", out.viscosity[0], 1.2e21, 1e-14);
  }
  {
    // eta0 (edot / edot_ref)^(1/n - 1) for n = 3, edot_ref = 1, as an
    // expression and built in.
    const CompositeMaterials<2> expression(one_material("", "if(edot > 0, edot^(1/3 - 1), 1)"),
                                           HistorySlots());
    auto                        power = one_material("", "");
    power.viscosity                   = {1.};
    power.stress_exponent             = {3.};
    const CompositeMaterials<2> built_in(power, HistorySlots());
    MaterialOutputs<2>          a, b;
    const auto                  in = one_point(0.1, 0.2, 3e-4, 0);
    expression.evaluate(in, a);
    built_in.evaluate(in, b);
    check_relative("power law as an expression equals the built-in one",
                   a.viscosity[0],
                   b.viscosity[0],
                   1e-15);
    check_relative("edot is sqrt(D:D / 2) of the deviator",
                   a.viscosity[0],
                   std::pow(3e-4, -2. / 3),
                   1e-14);
  }
  {
    const CompositeMaterials<2> m(one_material("", "x - 0.5"), HistorySlots());
    MaterialOutputs<2>          out;
    m.evaluate(one_point(0.25, 0.5, 0, 0), out);
    check_true("a viscosity that is not positive becomes NaN (the run stops on it)",
               std::isnan(out.viscosity[0]));
    check_true("an expression of x alone is linear", !m.is_nonlinear());
  }
  return failures;
}

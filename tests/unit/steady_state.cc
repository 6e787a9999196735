// The steady-state test without a mesh (Core::SteadyState): a decaying
// transient is called steady once its range over the window is small; a
// slow oscillation is not, though 10 consecutive steps near its maximum
// have rates below the tolerance (the test that counted steps only stopped
// there); a constant with solver noise is, though its rates per step never
// fall below the tolerance; a jump restarts the window; the state survives
// a checkpoint.

#include "check.h"

#include <cmath>
#include <map>
#include <strata/core/steady_state.h>
#include <string>

using namespace strata;
using namespace strata::test;

namespace
{
  /** Feed x(t) at steps of @p dt to @p steady until it reports a steady
   * state or @p t_end; returns the time of the report (-1: none). */
  template <typename F>
  double
  run(Core::SteadyState &steady, const F &x, const double dt, const double t_end)
  {
    unsigned int step = 0;
    for (double t = 0; t <= t_end; t += dt, ++step)
    {
      steady.observe(step, t, step > 0 ? dt : 0., x(t), 0.);
      if (steady.reached())
        return t;
    }
    return -1;
  }

  class MapVisitor : public Core::StateVisitor
  {
  public:
    std::map<std::string, double> values;
    bool                          load = false;

    void
    visit(const std::string &n, double &v) override
    {
      load ? void(v = values[n]) : void(values[n] = v);
    }
    void
    visit(const std::string &n, unsigned int &v) override
    {
      load ? void(v = values[n]) : void(values[n] = v);
    }
    void
    visit(const std::string &n, unsigned long &v) override
    {
      load ? void(v = values[n]) : void(values[n] = v);
    }
    void
    visit(const std::string &n, unsigned long long &v) override
    {
      load ? void(v = values[n]) : void(values[n] = v);
    }
    void
    visit(const std::string &n, bool &v) override
    {
      load ? void(v = values[n]) : void(values[n] = v);
    }
  };
} // namespace

int
main()
{
  const double tol = 1e-5;
  {
    // x = 1 + exp(-t / 0.02): the rate 50 exp(-t/0.02) / x falls below
    // 1e-5 at t = 0.02 ln(5e6) = 0.3085; a window of 5% of the run whose
    // range is below 1e-5 times its length starts near there, so the
    // report comes between 0.31 and 0.34, when the rate is below the
    // tolerance.
    Core::SteadyState steady(tol);
    const double      t = run(
      steady,
      [](const double t) { return 1 + std::exp(-t / 0.02); },
      1e-3,
      2.0);
    check_near("decay: steady at the end of a 5% window", t, 0.325, 0.015);
    check_near("decay: rate at the report below the tolerance",
               50 * std::exp(-t / 0.02) / (1 + std::exp(-t / 0.02)) < tol,
               1,
               0);
  }
  {
    // vrms = 193.239 (1 + 1e-7 n_k), n_k in [-1, 1] pseudo-random, at steps
    // of 7e-4: the rates per step, up to 2e-7 / 7e-4 = 3e-4, stay above
    // the tolerance, but the range over 5% of the run is below it once
    // 5e-7 t > 2e-7, t > 0.4.
    Core::SteadyState steady(tol);
    unsigned int      seed  = 12345;
    const auto        noise = [&seed]()
    {
      seed = 1103515245u * seed + 12345u;
      return (seed >> 8) / double(1u << 24) * 2 - 1;
    };
    const double t = run(
      steady,
      [&](const double) { return 193.239 * (1 + 1e-7 * noise()); },
      7e-4,
      2.0);
    check_near("noise 1e-7 at short steps: steady by t = 0.45", t > 0 && t < 0.45, 1, 0);
  }
  {
    // x = 1 + 1e-3 sin(2 pi t / P), P = 1, dt = 1e-5: near each maximum
    // the rate |2 pi 1e-3 cos| stays below 1e-5 for about 3e-4 of time,
    // i.e. 30 steps - enough for a test of 10 steps, not for a window of
    // 5% of the time run.
    Core::SteadyState steady(tol);
    const double      t = run(
      steady,
      [](const double t) { return 1 + 1e-3 * std::sin(2 * M_PI * t); },
      1e-5,
      3.0);
    check_near("oscillation: never steady (-1)", t, -1, 0);

    Core::SteadyState counting(tol, 10, 0.);
    const double      c = run(
      counting,
      [](const double t) { return 1 + 1e-3 * std::sin(2 * M_PI * t); },
      1e-5,
      3.0);
    check_near("oscillation: 10 steps alone are fooled near t = 0.25", c, 0.25, 2e-4);
  }
  {
    // x = 1 + t until t = 0.2 (rate about 1), then constant: the window
    // starts at the last step with a large rate.
    Core::SteadyState steady(tol);
    unsigned int      step = 0;
    double            when = -1;
    for (double t = 0; t <= 1.0 && when < 0; t += 1e-3, ++step)
    {
      steady.observe(step, t, step > 0 ? 1e-3 : 0., t < 0.2 ? 1. + t : 1.2, 2.);
      if (steady.reached())
        when = t;
    }
    check_near("window starts at t = 0.2", steady.window_start(), 0.2, 1.5e-3);
    check_near("steady 5% of the run past it (t = 0.2 / 0.95)", when, 0.211, 1.5e-3);
  }
  {
    // A constant vrms with a Nusselt number that still moves until t = 0.5:
    // no report before 5% of the run after that.
    Core::SteadyState steady(tol);
    unsigned int      step = 0;
    double            when = -1;
    for (double t = 0; t <= 1.0 && when < 0; t += 1e-3, ++step)
    {
      const double nu = t < 0.5 ? 5 + std::sin(40 * t) : 5.;
      steady.observe(step, t, step > 0 ? 1e-3 : 0., 1., nu);
      if (steady.reached())
        when = t;
    }
    check_near("Nusselt still moving until t = 0.5", when, 0.526, 1.5e-3);
  }
  {
    // Checkpoint: the window's state is written and read back.
    Core::SteadyState a(tol), b(tol);
    unsigned int      step = 0;
    for (double t = 0; t < 0.3; t += 1e-3, ++step)
      a.observe(step, t, step > 0 ? 1e-3 : 0., 1 + std::exp(-t / 0.02), 0.);
    MapVisitor v;
    a.visit_state(v);
    v.load = true;
    b.visit_state(v);
    double ta = -1, tb = -1;
    for (double t = 0.3; t <= 1 && (ta < 0 || tb < 0); t += 1e-3, ++step)
    {
      const double x = 1 + std::exp(-t / 0.02);
      a.observe(step, t, 1e-3, x, 0.);
      b.observe(step, t, 1e-3, x, 0.);
      if (ta < 0 && a.reached())
        ta = t;
      if (tb < 0 && b.reached())
        tb = t;
    }
    check_near("restored state reports at the same time", tb, ta, 1e-12);
  }
  return failures;
}

// The time step without a mesh (Core::TimeStepper): the Courant condition,
// the caps and their count, landing on timed changes and on the end time,
// the elastic step, and what happens after a solve that did not converge.

#include "check.h"

#include <limits>
#include <strata/core/input_error.h>
#include <strata/core/time_stepper.h>
#include <string>
#include <vector>

using namespace strata;
using namespace strata::test;

namespace
{
  Core::RunParameters
  run(const double courant, const double fixed, const double end_time)
  {
    Core::RunParameters p;
    p.courant_number  = courant;
    p.fixed_time_step = fixed;
    p.end_time        = end_time;
    return p;
  }
} // namespace

int
main()
{
  std::vector<std::string> notes;
  const auto               note = [&notes](const std::string &n) { notes.push_back(n); };

  {
    // Courant condition: dt = C * (shortest cell crossing time).
    Core::TimeStepper t(run(0.5, 0, 100), false, 0, {}, note);
    t.observe(0, 2.0, 0.01, true);
    check_near("Courant step", t.next(0, 1), 1.0, 1e-15);
    check_near("no cap below a quarter of the box", t.n_capped_steps(), 0, 0);
    // A fast flow: the fastest point moves at most a quarter of the side.
    t.observe(1, 2.0, 1.0, true);
    check_near("quarter-box cap", t.next(1, 1), 0.25, 1e-15);
    check_near("the cap is counted", t.n_capped_steps(), 1, 0);
    check_near("and announced once", notes.size(), 1, 0);
    t.observe(2, 2.0, 1.0, true);
    t.next(2, 1);
    check_near("the second cap is counted", t.n_capped_steps(), 2, 0);
    check_near("but not announced again", notes.size(), 1, 0);
    // The end time is reached exactly, without a sliver.
    t.observe(3, 2.0, 0.01, true);
    check_near("last step to the end time", t.next(99.5, 1), 0.5, 1e-12);
    check_near("no sliver of a step", t.next(99.0005, 1), 100 - 99.0005, 1e-12);
  }
  {
    // The iterated coupling of flow and temperature: the whole box per
    // step; a step whose iterations fail halves what later steps may carry.
    notes.clear();
    Core::TimeStepper t(run(100, 0, 100), false, 0, {}, note);
    t.iterate_coupling();
    t.observe(0, 0.01, 1.0, true);
    check_near("iterated: the whole box per step", t.next(0, 1), 1.0, 1e-15);
    t.coupling_failed(0, 1.0, 1);
    check_near("half of the failed step's share", t.largest_box_fraction(), 0.5, 1e-15);
    check_near("the failure is announced", notes.size(), 1, 0);
    check_near("the step again, half as long", t.next(0, 1), 0.5, 1e-15);
    // A failed step shorter than the cap (Courant-limited) halves its own
    // share, not the cap.
    t.observe(1, 0.001, 1.0, true);
    const double courant_step = t.next(1, 1);
    check_near("a Courant-limited step", courant_step, 0.1, 1e-15);
    t.coupling_failed(1, courant_step, 1);
    check_near("half of that step's share", t.largest_box_fraction(), 0.05, 1e-15);
    t.coupling_converged();
    check_near("a converged step lets the share grow by 1.2",
               t.largest_box_fraction(),
               0.06,
               1e-15);
    for (int i = 0; i < 30; ++i)
      t.coupling_converged();
    check_near("up to the whole box", t.largest_box_fraction(), 1.0, 0);
    bool thrown = false;
    try
    {
      for (int i = 0; i < 40; ++i)
        t.coupling_failed(2, t.next(2, 1), 1);
    }
    catch (const Core::RunError &e)
    {
      thrown = std::string(e.what()).find("Coupling iterations") != std::string::npos;
    }
    check_near("a coupling that never converges stops the run, naming the parameter", thrown, 1, 0);
  }
  {
    // When the run ends: the end time (within round-off), the step count,
    // or after the first solve without either.
    Core::TimeStepper t(run(0.5, 0, 1.0), false, 0, {}, note);
    check_near("not finished before the end time", t.finished(5, 0.999), 0, 0);
    check_near("finished at the end time", t.finished(5, 1.0 - 1e-14), 1, 0);
    Core::RunParameters by_steps = run(0.5, 0, 0);
    by_steps.max_steps           = 3;
    Core::TimeStepper s(by_steps, false, 0, {}, note);
    check_near("not finished before the step count", s.finished(2, 50.), 0, 0);
    check_near("finished at the step count", s.finished(3, 0.), 1, 0);
    Core::TimeStepper one(run(0.5, 0, 0), false, 0, {}, note);
    check_near("one solve without limits", one.finished(0, 0.), 1, 0);
  }
  {
    // With particles, a fixed step is cut to one cell crossing.
    Core::TimeStepper t(run(0.5, 10, 0), true, 0, {}, note);
    t.observe(0, 2.0, 1e-3, true);
    check_near("fixed step cut to one cell", t.next(0, 1), 2.0, 1e-15);
    Core::TimeStepper u(run(0.5, 1, 0), true, 0, {}, note);
    u.observe(0, 2.0, 1e-3, true);
    check_near("fixed step below one cell kept", u.next(0, 1), 1.0, 1e-15);
  }
  {
    // The elastic step bounds the step; timed changes are landed on.
    Core::TimeStepper t(run(1, 0, 0), false, 0.3, {0, 1.0, 2.5}, note);
    t.observe(0, 2.0, 1e-3, true);
    check_near("dte bounds the step", t.next(0, 1), 0.3, 1e-15);
    check_near("the change at t = 0 is due at 0", t.due_changes(0).size(), 1, 0);
    check_near("nothing else due at 0.5", t.due_changes(0.5).size(), 0, 0);
    check_near("land on the change at t = 1", t.next(0.9, 1), 0.1, 1e-12);
    const auto due = t.due_changes(1.0);
    check_near("the change at t = 1 is due at 1", due.size() == 1 && due[0] == 1, 1, 0);
    check_near("two changes applied", t.n_applied_changes(), 2, 0);
  }
  {
    // After an unconverged solve the step comes from the last converged
    // speeds, whatever the unconverged velocity was.
    Core::TimeStepper t(run(0.5, 0, 1000), false, 0, {}, note);
    t.observe(0, 2.0, 0.01, true);
    t.observe(1, 1e12, 1e-14, false);
    check_near("step from the last converged speeds", t.next(5, 1), 1.0, 1e-15);
    // Without any converged solve and without a fixed step: a run error.
    Core::TimeStepper u(run(0.5, 0, 1000), false, 0, {}, note);
    u.observe(0, 1e12, 1e-14, false);
    bool threw = false;
    try
    {
      u.next(0, 1);
    }
    catch (const Core::RunError &)
    {
      threw = true;
    }
    check_near("no converged solve: the run stops", threw, 1, 0);
  }
  {
    // A step of zero (here a Courant number of 0, which the parameter
    // file cannot give) before the end time stops the run, naming the step;
    // a flow at rest (an infinite crossing time) steps to the end time.
    Core::TimeStepper t(run(0, 0, 10), false, 0, {}, note);
    t.observe(3, 2.0, 0.5, true);
    std::string message;
    try
    {
      t.next(0, 1);
    }
    catch (const Core::RunError &e)
    {
      message = e.what();
    }
    check_near("a zero step before the end time stops the run",
               message.find("time step at step 3 is zero") != std::string::npos,
               1,
               0);
    Core::TimeStepper rest(run(0.5, 0, 10), false, 0, {}, note);
    rest.observe(0, std::numeric_limits<double>::infinity(), 0, true);
    check_near("a flow at rest steps to the end time", rest.next(2, 1), 8, 0);
    // Without an end time (one solve), a zero step is no error.
    Core::TimeStepper u(run(0.5, 0, 0), false, 0, {}, note);
    u.observe(0, std::numeric_limits<double>::infinity(), 0, true);
    check_near("zero step without an end time", u.next(0, 1), 0, 0);
  }
  return summary();
}

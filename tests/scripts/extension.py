#!/usr/bin/env python3
"""The extension of a viscoelastic-plastic layer (prm/extension.prm) against
its elastic loading prediction.

Before yield the layer (incompressible, between weak compressible
surroundings) stretches uniformly at eps(t) = v / L(t), L(t) = L0 + v t, so
that at every material point the stress invariant obeys
    d tau / dt = 2 mu v / L(t) - (mu / eta) tau,   tau(0) = 0,
which this script integrates. Asserted, from tracers.csv and statistics.csv:
  * loading: every tracer's tau_II within --slope-tolerance (relative) of
    the prediction while the prediction is below 90% of the yield stress;
  * saturation: no tracer exceeds the yield stress (1e-6 relative), the
    stress a yielding solve leaves (the next row's) is on it to 1e-6 (with
    --dt-over-dte r < 1: the fraction r of the way to it, eq. 30), and
    every tracer reaches it within --yield-time-tolerance of the predicted
    yield time;
  * no particle lost at the moving face;
  * with --max-midline-departure D: no tracer (they start on the layer's
    mid line y = 0.5) leaves it by more than D before the first tracer
    yields (the explicit stress coupling's instability bends the layer,
    doc/extension.md).
Prints the predicted and measured yield times.

  extension.py --strata build/strata --prm prm/extension.prm [--np 2]
      [--set ...] [--out DIR]
"""

import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import analytic, checks, options, run, statistics  # noqa: E402


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--out", help="keep the run here (default: a temporary folder)")
    ap.add_argument("--mu", type=float, default=1e6)
    ap.add_argument("--eta", type=float, default=1e8)
    ap.add_argument("--yield-stress", type=float, default=3e5)
    ap.add_argument("--velocity", type=float, default=5.0)
    ap.add_argument("--length", type=float, default=3.0)
    ap.add_argument("--slope-tolerance", type=float, default=5e-3)
    ap.add_argument("--yield-time-tolerance", type=float, default=0.05)
    ap.add_argument("--dt-over-dte", type=float, default=1.0,
                    help="advection step over elastic step (the stored stress's fraction per step)")
    ap.add_argument("--max-midline-departure", type=float,
                    help="largest |y - 0.5| of a tracer before yield")
    a = ap.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        out = a.out or tmp
        stats = run.Strata.from_args(a).statistics(out)
        rows = statistics.read(out, "tracers.csv")

    tau_y = a.yield_stress
    t_end = rows[-1]["time"]
    tau = analytic.extension_prediction(max(t_end, 1e-9), a.mu, a.eta, a.velocity, a.length)
    # Predicted yield time: first t with tau(t) >= tau_y.
    t_yield, t = None, 0.0
    while t <= t_end:
        if tau(t) >= tau_y:
            t_yield = t
            break
        t += t_end / 20000
    names = sorted({k[:-len("_stress_II")] for k in rows[0] if k.endswith("_stress_II")})
    c = checks.Checks()
    worst = 0.0
    for r in rows:
        if r["time"] <= 0 or tau(r["time"]) > 0.9 * tau_y:
            continue
        for n in names:
            e = abs(r[n + "_stress_II"] / tau(r["time"]) - 1)
            worst = max(worst, e)
    print("loading: largest relative deviation from the prediction %.2e (tolerance %.1e)"
          % (worst, a.slope_tolerance))
    if worst > a.slope_tolerance:
        c.fail("elastic loading off the prediction by %.2e" % worst)

    print("predicted yield time %s" % ("%.4f" % t_yield if t_yield else "beyond the run"))
    for n in names:
        over = max(r[n + "_stress_II"] for r in rows) / tau_y - 1
        if over > 1e-6:
            c.fail("tracer %s exceeds the yield stress by %.2e (relative)" % (n, over))
        # A row's yield flag belongs to the solve of that row; the stress
        # that solve produces is stored by the step, so it is the stress of
        # the next row (a row's stress is the state at its time).
        after = [(r, nxt) for r, nxt in zip(rows, rows[1:]) if r.get(n + "_yielding") == 1]
        # With dt < dte the stored stress moves the fraction dt / dte of the
        # way to the stress of the solve (the paper's eq. 30), which is on
        # the yield surface: tau_next = tau + (dt / dte) (tau_y - tau).
        on = [abs((nxt[n + "_stress_II"] - r[n + "_stress_II"])
                  - a.dt_over_dte * (tau_y - r[n + "_stress_II"])) / tau_y for r, nxt in after]
        if on and max(on) > 1e-6:
            c.fail("tracer %s yields %.2e off the yield surface" % (n, max(on)))
        first = after[0][1]["time"] if after else None
        print("tracer %s: first at yield at t = %s, largest tau_II %.6g"
              % (n, first, max(r[n + "_stress_II"] for r in rows)))
        if t_yield is not None:
            if first is None:
                c.fail("tracer %s never yields (predicted at t = %.4f)" % (n, t_yield))
            elif abs(first - t_yield) > a.yield_time_tolerance * t_yield:
                c.fail("tracer %s yields at t = %.4f, predicted %.4f" % (n, first, t_yield))
    if a.max_midline_departure is not None:
        first_yield = next((r["time"] for r in rows
                            if any(r.get(n + "_yielding") == 1 for n in names)), None)
        before = [r for r in rows if first_yield is None or r["time"] < first_yield]
        departure = max(abs(r[n + "_y"] - 0.5) for r in before for n in names)
        print("mid line: largest departure before yield %.2e over %d rows (limit %.1e)"
              % (departure, len(before), a.max_midline_departure))
        if not before or departure > a.max_midline_departure:
            c.fail("the layer's mid line departs by %.2e before yield" % departure)
    lost = sum(s.get("particles_lost", 0) for s in stats)
    print("particles lost: %d" % lost)
    if lost:
        c.fail("%d particles lost" % lost)
    return c.finish(count=False)


if __name__ == "__main__":
    sys.exit(main())

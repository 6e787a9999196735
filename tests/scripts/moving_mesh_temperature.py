#!/usr/bin/env python3
"""The temperature on a moving mesh (doc/energy.md, "The temperature on a
moving mesh"): the nodal temperatures move with the mesh, so the advection
takes the flow's velocity less the mesh's.

Modes:
  stretching: prm/benchmarks/stretching-diffusion.prm, a box stretching at
      V (its right face) with the material, kappa: the final temperature
      against A(t) cos(pi x / L(t)), L = L0 + V t, A = exp(-kappa pi^2 t /
      (L0 L)), at every node (temperature.csv), for each --dt; the largest
      error over the initial amplitude 1 at most --max-error, the observed
      order between the first two steps within 15% of --order.
  surface: case 1's free surface (prm/benchmarks/topography-relaxation.prm)
      with a temperature T = y / H that is only advected (kappa = 0): each
      tracer keeps the temperature of its starting height, T H = y0, within
      --max-error of the largest vertical displacement of the tracers (which
      is the error of a temperature that ignores the mesh's motion)."""

import csv
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run  # noqa: E402

# The surface mode's box height and tracers: near the surface over the crest
# (which sinks), the trough (which rises) and the nodal line, and at depth.
HEIGHT = 7e5
TRACERS = {"crest": (1e5, 6.99e5), "node": (7e5, 6.95e5), "trough": (1.4e6, 6.92e5),
           "crest_right": (2.7e6, 6.99e5), "deep": (1e5, 5e5)}


def stretching(a, strata, c, tmp):
    errors = []
    for dt in a.dt:
        out = os.path.join(tmp, "dt%g" % dt)
        rows = strata.statistics(out, ["Time/Fixed time step=%.17g" % dt,
                                       "Boundary conditions/Right velocity=%.17g" % a.velocity,
                                       "Temperature/Diffusivity=%.17g" % a.diffusivity],
                                 fields=False)
        t = rows[-1]["time"]
        length = a.length + a.velocity * t
        amplitude = math.exp(-a.diffusivity * math.pi ** 2 * t / (a.length * length))
        worst, right = 0.0, 0.0
        with open(os.path.join(out, "temperature.csv")) as f:
            for r in csv.DictReader(f):
                x = float(r["x"])
                right = max(right, x)
                worst = max(worst, abs(float(r["T"]) - amplitude * math.cos(math.pi * x / length)))
        c.check(abs(right - length) <= 1e-12 * length,
                "dt = %g: the box reached L = %.6f at t = %g (right nodes at %.15g)"
                % (dt, length, t, right))
        print("dt = %g: A(t) = %.6f, largest nodal error %.3e" % (dt, amplitude, worst))
        errors.append(worst)
        if a.max_error is not None:
            c.check(worst <= a.max_error, "dt = %g: error %.3e at most %.1e"
                    % (dt, worst, a.max_error))
    if a.order is not None and len(errors) >= 2:
        order = math.log(errors[0] / errors[1]) / math.log(a.dt[0] / a.dt[1])
        c.check(abs(order - a.order) <= 0.15 * a.order,
                "observed order in dt %.3f, expected %g within 15%%" % (order, a.order))


def surface(a, strata, c, tmp):
    names = list(TRACERS)
    sets = ["Temperature/Model temperature=true",
            "Temperature/Initial temperature=y / %.17g" % HEIGHT,
            "Temperature/Diffusivity=0",
            "Postprocess/Tracer names=" + ", ".join(names),
            "Postprocess/Tracer points=" + "; ".join("%.17g, %.17g" % p for p in TRACERS.values())]
    if a.dt:
        sets.append("Time/Fixed time step=%.17g" % a.dt[0])
    out = os.path.join(tmp, "surface")
    strata.statistics(out, sets, fields=False)
    rows = strata_rows(out)
    first, last = rows[0], rows[-1]
    moved, worst = 0.0, 0.0
    for n in names:
        c.check(n + "_temperature" in last, "tracer %s followed to the end" % n)
        if n + "_temperature" not in last:
            continue
        y0 = float(first[n + "_y"])
        dy = float(last[n + "_y"]) - y0
        off = float(last[n + "_temperature"]) * HEIGHT - y0
        print("%-12s y0 %.6g  moved %+9.2f m  T H - y0 %+9.3f m" % (n, y0, dy, off))
        moved = max(moved, abs(dy))
        worst = max(worst, abs(off))
    print("largest displacement %.1f m, largest temperature error %.3f m (%.2f%%)"
          % (moved, worst, 100 * worst / moved))
    c.check(moved > 1000, "the tracers moved (%.1f m)" % moved)
    if a.max_error is not None:
        c.check(worst <= a.max_error * moved, "error at most %.1f%% of the displacement"
                % (100 * a.max_error))


def strata_rows(out):
    with open(os.path.join(out, "tracers.csv")) as f:
        return list(csv.DictReader(f))


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--mode", choices=["stretching", "surface"], required=True)
    ap.add_argument("--dt", type=float, nargs="*", default=[])
    ap.add_argument("--velocity", type=float, default=1.0, help="stretching: V")
    ap.add_argument("--diffusivity", type=float, default=0.1, help="stretching: kappa")
    ap.add_argument("--length", type=float, default=1.0, help="stretching: L0 of the prm")
    ap.add_argument("--max-error", type=float)
    ap.add_argument("--order", type=float)
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    c = checks.Checks()
    with tempfile.TemporaryDirectory() as tmp:
        (stretching if a.mode == "stretching" else surface)(a, strata, c, tmp)
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

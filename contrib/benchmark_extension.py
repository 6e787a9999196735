#!/usr/bin/env python3
"""Cost of a viscoelastic-plastic time step on the extension scene
(prm/extension.prm) at two resolutions.

  /usr/bin/python3 contrib/benchmark_extension.py [--refinements 4 5] [--np 2]
        [--end-time 0.25] [--out doc/benchmarks]

Runs the scene once per refinement and splits the steps into phases: elastic
loading (no point at yield), uniform yield, and localisation (from the first
step whose nonlinear iterations exceed 5 after yield). Per phase: steps,
nonlinear iterations per step, linear (outer FGMRES) iterations per nonlinear
iteration, seconds per step. Writes extension-cost.csv and
extension-cost-table.md into --out. Timings are wall-clock seconds of one
run on this machine; compare them within the table only.
"""

import os
import sys
import tempfile

from strata_tools import ROOT, options, run, statistics


def phases(rows):
    yielded = next((i for i, r in enumerate(rows) if (r.get("yielding_fraction") or 0) > 0), len(rows))
    local = next((i for i in range(yielded, len(rows)) if rows[i]["nonlinear_iterations"] > 5), len(rows))
    return [("elastic loading", rows[1:yielded]), ("uniform yield", rows[yielded:local]),
            ("localisation", rows[local:]), ("whole run", rows[1:])]


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA, prm=None, np=2)
    ap.add_argument("--refinements", type=int, nargs="+", default=[4, 5])
    ap.add_argument("--end-time", type=float, default=0.25)
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    a = ap.parse_args()
    strata = run.Strata.from_args(a, prm=os.path.join(ROOT, "prm", "extension.prm"))
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for r in a.refinements:
            rows = strata.statistics(os.path.join(tmp, "r%d" % r),
                                     ["Geometry/Global refinement=%d" % r,
                                      "Time/End time=%g" % a.end_time], fields=False)
            cells = "%d x %d" % (3 * 2 ** r, 2 ** r)
            for name, part in phases(rows):
                if not part:
                    continue
                nl = sum(p["nonlinear_iterations"] for p in part)
                outer = sum(p["outer_iterations"] for p in part)
                seconds = part[-1]["wall_seconds"] - rows[rows.index(part[0]) - 1]["wall_seconds"]
                results.append({
                    "cells": cells, "particles": int(rows[-1]["particles"]), "phase": name,
                    "steps": len(part), "t_from": part[0]["time"], "t_to": part[-1]["time"],
                    "nonlinear_per_step": nl / len(part),
                    "max_nonlinear": max(p["nonlinear_iterations"] for p in part),
                    "outer_per_nonlinear": outer / nl, "seconds_per_step": seconds / len(part),
                    "unconverged_steps": sum(1 for p in part if p["converged"] == 0)})
                print(results[-1])
    os.makedirs(a.out, exist_ok=True)
    statistics.write_csv(os.path.join(a.out, "extension-cost.csv"), results)
    statistics.write_markdown(
        os.path.join(a.out, "extension-cost-table.md"),
        ["cells", "particles", "phase", "steps", "t", "nonlinear it./step (max)",
         "FGMRES it./nonlinear it.", "s/step", "unconverged steps"],
        [[x["cells"], "%d" % x["particles"], x["phase"], "%d" % x["steps"],
          "%.3f-%.3f" % (x["t_from"], x["t_to"]),
          "%.1f (%d)" % (x["nonlinear_per_step"], x["max_nonlinear"]),
          "%.1f" % x["outer_per_nonlinear"], "%.2f" % x["seconds_per_step"],
          "%d" % x["unconverged_steps"]] for x in results])
    print("wrote", os.path.join(a.out, "extension-cost-table.md"))


if __name__ == "__main__":
    sys.exit(main())

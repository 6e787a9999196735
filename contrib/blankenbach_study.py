#!/usr/bin/env python3
"""Blankenbach et al. (1989) cases 1a and 1b at several resolutions: how Nu,
Vrms, q1 and q2 converge with h, and what a run to steady state costs
(steps, wall time, seconds per step split into Stokes and temperature work).

  /usr/bin/python3 contrib/blankenbach_study.py [--out doc/benchmarks] [--quick]
        [--strata build/strata]

Each run starts from the conductive profile with the perturbation of
prm/blankenbach-1a.prm and stops at steady state ('Time/Steady state
tolerance' = 1e-5 per time unit). Writes blankenbach.csv and
blankenbach-table.md into --out. One run at a time on one core; timings are
wall-clock seconds on this machine, to compare within the table only.
"""

import os
import sys
import tempfile

from strata_tools import ROOT, analytic, options, run, statistics

RUNS = [("1a", "Q2-P1disc", r) for r in (3, 4, 5, 6)] + \
       [("1a", "Q1-P0", r) for r in (4, 5, 6)] + \
       [("1b", "Q2-P1disc", r) for r in (4, 5, 6)]
RA = {"1a": 1e4, "1b": 1e5}


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA, prm=None)
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    ap.add_argument("--quick", action="store_true", help="only the two coarsest of each")
    ap.add_argument("--max-refinement", type=int, default=6,
                    help="leave out meshes finer than 2^R cells per direction")
    a = ap.parse_args()
    strata = run.Strata.from_args(a, prm=os.path.join(ROOT, "prm", "blankenbach-1a.prm"))
    rows = []
    runs = [r for r in RUNS if r[2] <= a.max_refinement]
    if a.quick:
        runs = [r for r in runs if r[2] <= (4 if r[1] == "Q2-P1disc" else 5)]
    with tempfile.TemporaryDirectory() as tmp:
        for case, element, r in runs:
            stats = strata.statistics(os.path.join(tmp, "%s-%s-%d" % (case, element, r)), [
                "Gravity/Magnitude=%g" % RA[case], "Discretization/Stokes element=" + element,
                "Geometry/Global refinement=%d" % r, "Time/End time=2",
                "Time/Steady state tolerance=1e-5"], fields=False)
            last = stats[-1]
            ref = analytic.BLANKENBACH[case]
            steps = stats[1:]
            stokes = sum(s["assembly_seconds"] + s["preconditioner_seconds"] + s["solve_seconds"]
                         for s in steps) / len(steps)
            heat = sum(s["temperature_seconds"] for s in steps) / len(steps)
            row = {"case": case, "element": element, "cells": "%d x %d" % (2 ** r, 2 ** r),
                   "dofs": int(last["dofs"]), "steps": int(last["step"]), "t_steady": last["time"],
                   "wall_seconds": last["wall_seconds"], "stokes_s_per_step": stokes,
                   "temperature_s_per_step": heat}
            for k, v in ref.items():
                row[k] = last[k]
                row[k + "_error"] = last[k] / v - 1
            rows.append(row)
            print(row, flush=True)
    os.makedirs(a.out, exist_ok=True)
    statistics.write_csv(os.path.join(a.out, "blankenbach.csv"), rows)
    statistics.write_markdown(
        os.path.join(a.out, "blankenbach-table.md"),
        ["case", "element", "cells", "Nu (error)", "Vrms (error)", "q1 (error)", "q2 (error)",
         "steps to steady", "t", "wall s", "Stokes s/step", "temperature s/step"],
        [[x["case"], x["element"], x["cells"], "%.5f (%+.2e)" % (x["nusselt"], x["nusselt_error"]),
          "%.4f (%+.2e)" % (x["vrms"], x["vrms_error"]), "%.4f (%+.2e)" % (x["q1"], x["q1_error"]),
          "%.4f (%+.2e)" % (x["q2"], x["q2_error"]), "%d" % x["steps"], "%.3f" % x["t_steady"],
          "%.1f" % x["wall_seconds"], "%.4f" % x["stokes_s_per_step"],
          "%.4f" % x["temperature_s_per_step"]] for x in rows])
    print("wrote", os.path.join(a.out, "blankenbach-table.md"))


if __name__ == "__main__":
    sys.exit(main())

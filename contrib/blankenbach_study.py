#!/usr/bin/env python3
"""Blankenbach et al. (1989) cases 1a, 1b and 1c at several resolutions: how Nu,
Vrms, q1 and q2 converge with h (with the observed order between successive
meshes), and what a run to steady state costs (steps, wall time, seconds
per step split into Stokes and temperature work), for each temperature
stabilisation asked for.

  /usr/bin/python3 contrib/blankenbach_study.py [--out doc/benchmarks] [--quick]
        [--strata build/strata] [--max-refinement 6]
        [--stabilizations SUPG "entropy viscosity" none] [--cases 1a 1b 1c]
        [--elements Q2-P1disc Q1-P0] [--merge earlier/blankenbach.csv]

Each run starts from the conductive profile with the perturbation of
prm/blankenbach-1a.prm and stops at steady state ('Time/Steady state
tolerance' = 1e-5 per time unit; 1c as in prm/blankenbach-1c.prm: Courant
number 4, 1e-4, at most to t = 0.5), with one Stokes solve per step.
--merge adds the rows to those of an earlier blankenbach.csv (replacing
the same runs) and recomputes the orders over all of them. Writes
blankenbach.csv and
blankenbach-table.md into --out. One run at a time on one core; timings are
wall-clock seconds on this machine, to compare within the table only.
"""

import math
import os
import sys
import tempfile

from strata_tools import ROOT, analytic, options, run, statistics

RUNS = [("1a", "Q2-P1disc", r) for r in (3, 4, 5, 6)] + \
       [("1a", "Q1-P0", r) for r in (4, 5, 6)] + \
       [("1b", "Q2-P1disc", r) for r in (4, 5, 6)] + \
       [("1b", "Q1-P0", r) for r in (4, 5, 6)] + \
       [("1c", "Q2-P1disc", r) for r in (4, 5, 6)] + \
       [("1c", "Q1-P0", r) for r in (4, 5, 6)]
QUANTITIES = ("nusselt", "vrms", "q1", "q2")
RA = {"1a": 1e4, "1b": 1e5, "1c": 1e6}
# End time, steady-state tolerance and Courant number of each case (1a's
# Courant number 8 for 1a and 1b, prm/blankenbach-1c.prm's for 1c).
TIME = {"1a": ("2", "1e-5", "8"), "1b": ("2", "1e-5", "8"), "1c": ("0.5", "1e-4", "4")}


def order(x):
    return "" if math.isnan(x) else "%.2f" % x


def read_rows(path):
    """The rows of a blankenbach.csv, numbers as floats."""
    import csv
    text = ("case", "element", "stabilization", "cells")
    with open(path) as f:
        return [{k: (v if k in text else float(v)) for k, v in r.items()}
                for r in csv.DictReader(f)]


def merged(old, new):
    """@p old with the rows of @p new added (replacing a row of the same case,
    element, stabilisation and mesh), in the order of RUNS per stabilisation."""
    key = lambda x: (x["case"], x["element"], x["stabilization"], x["cells"])
    rows = {key(x): x for x in old}
    rows.update({key(x): x for x in new})
    stabs = list(dict.fromkeys(x["stabilization"] for x in old + new))
    place = {(c, e, "%d x %d" % (2 ** r, 2 ** r)): i for i, (c, e, r) in enumerate(RUNS)}
    return sorted(rows.values(), key=lambda x: (stabs.index(x["stabilization"]),
                                                place.get(key(x)[:2] + key(x)[3:], 1e9)))


def set_orders(rows):
    """log2 of the error ratio to the next coarser mesh of the same case,
    element and stabilisation (rows in the order of refinement)."""
    for i, row in enumerate(rows):
        before = [x for x in rows[:i] if (x["case"], x["element"], x["stabilization"]) ==
                  (row["case"], row["element"], row["stabilization"])]
        for k in QUANTITIES:
            e0 = abs(before[-1][k + "_error"]) if before else 0
            e1 = abs(row[k + "_error"])
            row[k + "_order"] = math.log2(e0 / e1) if e0 > 0 and e1 > 0 else float("nan")


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA, prm=None)
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    ap.add_argument("--quick", action="store_true", help="only the two coarsest of each")
    ap.add_argument("--max-refinement", type=int, default=6,
                    help="leave out meshes finer than 2^R cells per direction")
    ap.add_argument("--stabilizations", nargs="+", default=["SUPG"],
                    help="values of 'Temperature/Stabilization' to run")
    ap.add_argument("--cases", nargs="+", default=sorted(RA), choices=sorted(RA),
                    help="which of the cases to run")
    ap.add_argument("--elements", nargs="+", default=["Q2-P1disc", "Q1-P0"],
                    choices=["Q2-P1disc", "Q1-P0"], help="which elements to run")
    ap.add_argument("--merge", help="a blankenbach.csv of an earlier run: its rows are kept "
                    "(replaced where this run has the same case, element, stabilisation and "
                    "mesh) and the orders recomputed over all rows")
    a = ap.parse_args()
    strata = run.Strata.from_args(a, prm=os.path.join(ROOT, "prm", "blankenbach-1a.prm"))
    rows = []
    runs = [r for r in RUNS if r[2] <= a.max_refinement and r[0] in a.cases and
            r[1] in a.elements]
    if a.quick:
        runs = [r for r in runs if r[2] <= (4 if r[1] == "Q2-P1disc" else 5)]
    runs = [(c, e, r, st) for st in a.stabilizations for c, e, r in runs]
    failed = []
    with tempfile.TemporaryDirectory() as tmp:
        for case, element, r, stab in runs:
            try:
                stats = strata.statistics(os.path.join(tmp, "%s-%s-%d-%s" % (
                    case, element, r, stab.replace(" ", "_"))), [
                    "Gravity/Magnitude=%g" % RA[case], "Discretization/Stokes element=" + element,
                    "Geometry/Global refinement=%d" % r, "Time/End time=" + TIME[case][0],
                    "Time/Steady state tolerance=" + TIME[case][1],
                    "Time/Courant number=" + TIME[case][2], "Temperature/Stabilization=" + stab,
                    # The table's runs: one Stokes solve per step (the
                    # shipped scenes iterate the coupling, doc/energy.md).
                    "Temperature/Coupling iterations=1"],
                    fields=False)
            except run.StrataError as e:
                # A run that stops is a result too: kept with its message.
                failed.append((case, element, "%d x %d" % (2 ** r, 2 ** r), stab,
                               run.message(e.stderr or str(e))))
                print("failed:", failed[-1], flush=True)
                continue
            last = stats[-1]
            ref = analytic.BLANKENBACH[case]
            steps = stats[1:]
            stokes = sum(s["assembly_seconds"] + s["preconditioner_seconds"] + s["solve_seconds"]
                         for s in steps) / len(steps)
            heat = sum(s["temperature_seconds"] for s in steps) / len(steps)
            row = {"case": case, "element": element, "stabilization": stab,
                   "cells": "%d x %d" % (2 ** r, 2 ** r),
                   "dofs": int(last["dofs"]), "steps": int(last["step"]), "t_steady": last["time"],
                   "wall_seconds": last["wall_seconds"], "stokes_s_per_step": stokes,
                   "temperature_s_per_step": heat}
            for k, v in ref.items():
                row[k] = last[k]
                row[k + "_error"] = last[k] / v - 1
            rows.append(row)
            print(row, flush=True)
    if a.merge:
        rows = merged(read_rows(a.merge), rows)
    set_orders(rows)
    os.makedirs(a.out, exist_ok=True)
    statistics.write_csv(os.path.join(a.out, "blankenbach.csv"), rows)
    statistics.write_markdown(
        os.path.join(a.out, "blankenbach-table.md"),
        ["case", "element", "stabilisation", "cells", "Nu (error)", "order", "Vrms (error)",
         "order", "q1 (error)", "order", "q2 (error)", "order",
         "steps to steady", "t", "wall s", "Stokes s/step", "temperature s/step"],
        [[x["case"], x["element"], x["stabilization"], x["cells"],
          "%.5f (%+.2e)" % (x["nusselt"], x["nusselt_error"]), order(x["nusselt_order"]),
          "%.4f (%+.2e)" % (x["vrms"], x["vrms_error"]), order(x["vrms_order"]),
          "%.4f (%+.2e)" % (x["q1"], x["q1_error"]), order(x["q1_order"]),
          "%.4f (%+.2e)" % (x["q2"], x["q2_error"]), order(x["q2_order"]),
          "%d" % x["steps"], "%.3f" % x["t_steady"],
          "%.1f" % x["wall_seconds"], "%.4f" % x["stokes_s_per_step"],
          "%.4f" % x["temperature_s_per_step"]] for x in rows])
    if failed:
        with open(os.path.join(a.out, "blankenbach-table.md"), "a") as f:
            f.write("\nRuns that stopped:\n\n")
            for case, element, cells, stab, text in failed:
                f.write("- %s %s %s %s: %s\n" % (case, element, stab, cells, text))
    print("wrote", os.path.join(a.out, "blankenbach-table.md"))


if __name__ == "__main__":
    sys.exit(main())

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

import argparse
import csv
import os
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "scripts"))
import strata_run  # noqa: E402


def phases(rows):
    yielded = next((i for i, r in enumerate(rows) if (r.get("yielding_fraction") or 0) > 0), len(rows))
    local = next((i for i in range(yielded, len(rows)) if rows[i]["nonlinear_iterations"] > 5), len(rows))
    return [("elastic loading", rows[1:yielded]), ("uniform yield", rows[yielded:local]),
            ("localisation", rows[local:]), ("whole run", rows[1:])]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--strata", default=os.path.join(ROOT, "build", "strata"))
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--refinements", type=int, nargs="+", default=[4, 5])
    ap.add_argument("--end-time", type=float, default=0.25)
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    a = ap.parse_args()
    prm = os.path.join(ROOT, "prm", "extension.prm")
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for r in a.refinements:
            out = os.path.join(tmp, "r%d" % r)
            strata_run.run(a.strata, prm, a.np, a.mpiexec,
                           ["Geometry/Global refinement=%d" % r, "Time/End time=%g" % a.end_time,
                            "Output/Write fields=false", "Output directory=" + out])
            rows = strata_run.read_statistics(out)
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
    with open(os.path.join(a.out, "extension-cost.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(results[0]))
        w.writeheader()
        w.writerows(results)
    with open(os.path.join(a.out, "extension-cost-table.md"), "w") as f:
        f.write("| cells | particles | phase | steps | t | nonlinear it./step (max) | "
                "FGMRES it./nonlinear it. | s/step | unconverged steps |\n")
        f.write("|---|---|---|---|---|---|---|---|---|\n")
        for x in results:
            f.write("| %s | %d | %s | %d | %.3f-%.3f | %.1f (%d) | %.1f | %.2f | %d |\n" % (
                x["cells"], x["particles"], x["phase"], x["steps"], x["t_from"], x["t_to"],
                x["nonlinear_per_step"], x["max_nonlinear"], x["outer_per_nonlinear"],
                x["seconds_per_step"], x["unconverged_steps"]))
    print("wrote", os.path.join(a.out, "extension-cost-table.md"))


if __name__ == "__main__":
    sys.exit(main())

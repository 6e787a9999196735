#!/usr/bin/env python3
"""Stokes solver benchmark on SolCx: cost and accuracy against mesh size,
element, viscosity jump and viscosity averaging.

For each combination it runs build/strata once and records DoFs, setup /
assembly / AMG set-up / solve seconds, outer and inner iterations, peak
memory and the error norms. The jump lies on a cell face for 2^r cells per
direction (x = 1/2) and inside cells at x = 1/3, which no face of the
2^r-cell mesh meets, where averaging matters.

  contrib/benchmark_stokes.py [--quick] [--np 1] [--out doc/benchmarks]

writes stokes-solver.csv and stokes-solver-table.md into --out. The full
study takes about half an hour on two cores; --quick runs the three
smallest meshes only. Timings are wall-clock seconds of one run; compare
them only within one table.
"""

import argparse
import csv
import itertools
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "scripts"))
import strata_run  # noqa: E402

# element: refinements (2^r cells per direction); the jump is on a cell face
# at x = 1/2 and inside cells at x = 1/3.
MESHES = {"Q2-P1disc": [4, 5, 6, 7, 8], "Q1-P0": [5, 6, 7, 8, 9]}
POSITIONS = {"face": 0.5, "inside": 1. / 3.}
JUMPS = [1e2, 1e4, 1e6, 1e8]
COLUMNS = ["dofs", "setup_seconds", "assembly_seconds", "preconditioner_seconds",
           "solve_seconds", "outer_iterations", "inner_iterations", "converged",
           "peak_memory_MB", "u_L2", "p_L2"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--strata", default=os.path.join(ROOT, "build", "strata"))
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    ap.add_argument("--set", action="append", default=[],
                    help="extra --set for every run, e.g. 'Stokes solver/Augmented Lagrangian=10'")
    ap.add_argument("--name", default="stokes-solver")
    ap.add_argument("--elements", nargs="+", default=list(MESHES), choices=list(MESHES))
    ap.add_argument("--max-refinement", type=int, default=99,
                    help="leave out meshes finer than 2^R cells per direction")
    ap.add_argument("--jumps", type=float, nargs="+", default=JUMPS,
                    help="viscosity jumps (default %s)" % JUMPS)
    a = ap.parse_args()
    prm = os.path.join(ROOT, "prm", "benchmarks", "solcx.prm")

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for element in a.elements:
            refinements = [r for r in MESHES[element] if r <= a.max_refinement]
            for position, x_jump in POSITIONS.items():
                if a.quick:
                    refinements = refinements[:3]
                averagings = ["none"] if position == "face" else ["none", "harmonic"]
                for jump, averaging, r in itertools.product(a.jumps, averagings, refinements):
                    out = os.path.join(tmp, "run")
                    sets = a.set + [
                        "Discretization/Stokes element=" + element,
                        "Benchmark/SolCx/Jump position=%.17g" % x_jump,
                        "Geometry/Global refinement=%d" % r,
                        "Benchmark/SolCx/Viscosity right=%g" % jump,
                        "Materials/Viscosity averaging=" + averaging,
                        "Stokes solver/On nonconvergence=warn",
                        "Output/Write fields=false",
                        "Output directory=" + out]
                    strata_run.run(a.strata, prm, a.np, sets=sets)
                    s = strata_run.read_statistics(out)[-1]
                    row = {"element": element, "jump_position": position, "jump": jump,
                           "averaging": averaging, "cells": 2 ** r}
                    row.update({c: s[c] for c in COLUMNS})
                    rows.append(row)
                    print("%-9s %-6s jump %-5g %-8s %4d cells: %8d DoFs, %3d outer (%4d inner), "
                          "solve %.2f s, u_L2 %.3e" % (element, position, jump, averaging,
                                                       row["cells"], s["dofs"], s["outer_iterations"],
                                                       s["inner_iterations"], s["solve_seconds"], s["u_L2"]),
                          flush=True)

    os.makedirs(a.out, exist_ok=True)
    fields = ["element", "jump_position", "jump", "averaging", "cells"] + COLUMNS
    with open(os.path.join(a.out, a.name + ".csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(a.out, a.name + "-table.md"), "w") as f:
        f.write("| element | jump at | jump | averaging | cells | DoFs | setup s | assembly s "
                "| AMG s | solve s | outer | inner | peak MB | u_L2 | p_L2 |\n")
        f.write("|" + "---|" * 15 + "\n")
        for r in rows:
            f.write("| %s | %s | %g | %s | %d | %d | %.2f | %.2f | %.2f | %.2f | %d%s | %d | %.0f "
                    "| %.3e | %.3e |\n" % (
                        r["element"], r["jump_position"], r["jump"], r["averaging"], r["cells"],
                        r["dofs"], r["setup_seconds"], r["assembly_seconds"],
                        r["preconditioner_seconds"], r["solve_seconds"], r["outer_iterations"],
                        "" if r["converged"] else " (not converged)", r["inner_iterations"],
                        r["peak_memory_MB"], r["u_L2"], r["p_L2"]))
    print("wrote", os.path.join(a.out, a.name + ".csv"), "and", a.name + "-table.md")


if __name__ == "__main__":
    sys.exit(main())

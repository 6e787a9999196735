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

import itertools
import os
import sys
import tempfile

from strata_tools import ROOT, options, run, statistics

# element: refinements (2^r cells per direction); the jump is on a cell face
# at x = 1/2 and inside cells at x = 1/3.
MESHES = {"Q2-P1disc": [4, 5, 6, 7, 8], "Q1-P0": [5, 6, 7, 8, 9]}
POSITIONS = {"face": 0.5, "inside": 1. / 3.}
JUMPS = [1e2, 1e4, 1e6, 1e8]
COLUMNS = ["dofs", "setup_seconds", "assembly_seconds", "preconditioner_seconds",
           "solve_seconds", "outer_iterations", "inner_iterations", "converged",
           "peak_memory_MB", "u_L2", "p_L2"]


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA, prm=None)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    ap.add_argument("--name", default="stokes-solver")
    ap.add_argument("--elements", nargs="+", default=list(MESHES), choices=list(MESHES))
    ap.add_argument("--max-refinement", type=int, default=99,
                    help="leave out meshes finer than 2^R cells per direction")
    ap.add_argument("--jumps", type=float, nargs="+", default=JUMPS,
                    help="viscosity jumps (default %s)" % JUMPS)
    a = ap.parse_args()
    strata = run.Strata.from_args(a, prm=os.path.join(ROOT, "prm", "benchmarks", "solcx.prm"))

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for element in a.elements:
            refinements = [r for r in MESHES[element] if r <= a.max_refinement]
            for position, x_jump in POSITIONS.items():
                if a.quick:
                    refinements = refinements[:3]
                averagings = ["none"] if position == "face" else ["none", "harmonic"]
                for jump, averaging, r in itertools.product(a.jumps, averagings, refinements):
                    sets = [
                        "Discretization/Stokes element=" + element,
                        "Benchmark/SolCx/Jump position=%.17g" % x_jump,
                        "Geometry/Global refinement=%d" % r,
                        "Benchmark/SolCx/Viscosity right=%g" % jump,
                        "Materials/Viscosity averaging=" + averaging,
                        "Stokes solver/On nonconvergence=warn"]
                    s = strata.statistics(os.path.join(tmp, "run"), sets, fields=False)[-1]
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
    statistics.write_csv(os.path.join(a.out, a.name + ".csv"), rows, fields)
    statistics.write_markdown(
        os.path.join(a.out, a.name + "-table.md"),
        ["element", "jump at", "jump", "averaging", "cells", "DoFs", "setup s", "assembly s",
         "AMG s", "solve s", "outer", "inner", "peak MB", "u_L2", "p_L2"],
        [[r["element"], r["jump_position"], "%g" % r["jump"], r["averaging"], "%d" % r["cells"],
          "%d" % r["dofs"], "%.2f" % r["setup_seconds"], "%.2f" % r["assembly_seconds"],
          "%.2f" % r["preconditioner_seconds"], "%.2f" % r["solve_seconds"],
          "%d%s" % (r["outer_iterations"], "" if r["converged"] else " (not converged)"),
          "%d" % r["inner_iterations"], "%.0f" % r["peak_memory_MB"], "%.3e" % r["u_L2"],
          "%.3e" % r["p_L2"]] for r in rows])
    print("wrote", os.path.join(a.out, a.name + ".csv"), "and", a.name + "-table.md")


if __name__ == "__main__":
    sys.exit(main())

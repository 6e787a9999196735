#!/usr/bin/env python3
"""Stokes solver benchmark in 3D: the sinking sphere of
prm/benchmarks/sinking-sphere-3d.prm (viscosity 1e3 in a unit cube of
viscosity 1, Q2-P1disc, the material at the Gauss points, no averaging:
the jump lies inside the cells the sphere cuts) on 8^3 and 16^3 cells,
with each way of applying the velocity block's inverse (geometric
multigrid, the default, or AMG; V-cycles or CG inner solves) and each
Schur complement approximation.

  /usr/bin/python3 contrib/benchmark_stokes_3d.py [--refinements 3 4] [--np 1]
      [--contrasts 1e3] [--out doc/benchmarks]

For each run it prints DoFs, outer and inner iterations, preconditioner set-up and
solve seconds, whole-run wall seconds and peak memory, and writes
stokes-solver-3d.csv and stokes-solver-3d-table.md into --out. Seconds are
wall-clock seconds of one run each: compare them within one run of this
script. 8^3 and 16^3 with the six solver settings take about 5 minutes
on one core; refinement 5 (32^3, 960,000 DoFs) about half an hour per
setting and 4-6 GB.
"""

import os
import sys
import tempfile

from strata_tools import ROOT, options, run, statistics

# label: settings of subsection 'Stokes solver'. The default V-cycle is
# geometric multigrid; "AMG" rows use Trilinos ML's instead.
AMG = "Stokes solver/Velocity preconditioner=AMG"
CG = "Stokes solver/Velocity block solve=CG"
WEIGHTED = "Stokes solver/Schur complement approximation=viscosity-weighted mass"
SOLVERS = {
    "default": [],
    "CG": [CG],
    "AMG": [AMG],
    "AMG, CG": [AMG, CG],
    "default, weighted mass": [WEIGHTED],
    "AMG, weighted mass": [AMG, WEIGHTED],
}
COLUMNS = ["dofs", "outer_iterations", "inner_iterations", "cg_fallbacks", "converged",
           "preconditioner_seconds", "solve_seconds", "wall_seconds", "peak_memory_MB", "vrms"]


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA, prm=None)
    ap.add_argument("--refinements", type=int, nargs="+", default=[3, 4])
    ap.add_argument("--contrasts", type=float, nargs="+", default=[1e3])
    ap.add_argument("--solvers", nargs="+", default=list(SOLVERS), choices=list(SOLVERS))
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    ap.add_argument("--name", default="stokes-solver-3d")
    a = ap.parse_args()
    strata = run.Strata.from_args(
        a, prm=os.path.join(ROOT, "prm", "benchmarks", "sinking-sphere-3d.prm"))

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for contrast in a.contrasts:
            for r in a.refinements:
                for label in a.solvers:
                    sets = ["Geometry/Global refinement=%d" % r,
                            "Materials/Viscosity=fluid: 1, sphere: %g" % contrast,
                            "Stokes solver/On nonconvergence=warn"] + SOLVERS[label]
                    s = strata.statistics(os.path.join(tmp, "run"), sets, fields=False)[-1]
                    row = {"contrast": contrast, "cells": 2 ** r, "ranks": a.np, "solver": label}
                    row.update({c: s[c] for c in COLUMNS})
                    rows.append(row)
                    print("contrast %-5g %3d^3 cells, %d rank(s), %-28s %8d DoFs: %4d outer "
                          "(%5d inner)%s, preconditioner %.2f s, solve %.2f s, wall %.2f s, %.0f MB"
                          % (contrast, 2 ** r, a.np, label, s["dofs"], s["outer_iterations"],
                             s["inner_iterations"], "" if s["converged"] else " NOT CONVERGED",
                             s["preconditioner_seconds"], s["solve_seconds"], s["wall_seconds"],
                             s["peak_memory_MB"]), flush=True)

    os.makedirs(a.out, exist_ok=True)
    fields = ["contrast", "cells", "ranks", "solver"] + COLUMNS
    statistics.write_csv(os.path.join(a.out, a.name + ".csv"), rows, fields)
    statistics.write_markdown(
        os.path.join(a.out, a.name + "-table.md"),
        ["contrast", "cells", "ranks", "velocity block solve", "DoFs", "outer", "inner",
         "CG took over", "preconditioner s", "solve s", "wall s", "peak MB"],
        [["%g" % r["contrast"], "%d^3" % r["cells"], "%d" % r["ranks"], r["solver"],
          "%d" % r["dofs"],
          "%d%s" % (r["outer_iterations"], "" if r["converged"] else " (not converged)"),
          "%d" % r["inner_iterations"], "yes" if r["cg_fallbacks"] else "no",
          "%.2f" % r["preconditioner_seconds"], "%.2f" % r["solve_seconds"],
          "%.2f" % r["wall_seconds"], "%.0f" % r["peak_memory_MB"]] for r in rows])
    print("wrote", os.path.join(a.out, a.name + ".csv"), "and", a.name + "-table.md")


if __name__ == "__main__":
    sys.exit(main())

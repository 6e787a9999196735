#!/usr/bin/env python3
"""Cost of the particle work against the Stokes solve.

Runs the sinking-block scene with 25 particles per cell (random layout) on
meshes with about 1e5, 3e5 and 1e6 particles, for both elements with their
default weights, and reports per time step (mean over steps 2..N):
advection (velocity evaluation and position updates) and sorting in ns per
particle, weight fitting in microseconds per cell, population control, and
the Stokes assembly, AMG set-up and solve, with the particle share of the
step.

  /usr/bin/python3 contrib/benchmark_particles.py [--steps 6] [--np 1]
        [--sizes 64 110 200] [--elements Q1-P0 Q2-P1disc] [--out doc/benchmarks]

writes particles.csv and particles-table.md into --out.
"""

import os
import sys
import tempfile

from strata_tools import ROOT, options, run, statistics

SIZES = [64, 110, 200]  # cells per direction: 25 n^2 ~ 1e5, 3e5, 1e6


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA, prm=None)
    ap.add_argument("--steps", type=int, default=6)
    ap.add_argument("--sizes", type=int, nargs="+", default=SIZES,
                    help="cells per direction of the meshes")
    ap.add_argument("--elements", nargs="+", default=["Q1-P0", "Q2-P1disc"])
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    a = ap.parse_args()
    strata = run.Strata.from_args(a, prm=os.path.join(ROOT, "prm", "sinking-block.prm"))
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for element in a.elements:
            for n in a.sizes:
                s = strata.statistics(os.path.join(tmp, "run"), [
                    "Discretization/Stokes element=" + element,
                    "Geometry/Cells per direction=%d" % n, "Geometry/Global refinement=0",
                    "Particles/Particles per cell=25", "Particles/Initial layout=random",
                    "Time/Maximum number of steps=%d" % a.steps, "Time/End time=0"],
                    fields=False)
                steps = s[2:]
                mean = lambda key: sum(r[key] for r in steps) / len(steps)  # noqa: E731
                step_seconds = (s[-1]["wall_seconds"] - s[1]["wall_seconds"]) / (len(s) - 2)
                particles = sum(r["particles"] for r in steps) / len(steps)
                cells = n * n
                particle_work = (mean("particle_advect_seconds") + mean("particle_sort_seconds")
                                 + mean("particle_control_seconds") + mean("particle_weights_seconds"))
                row = {
                    "element": element, "cells": cells, "dofs": s[-1]["dofs"],
                    "particles": particles,
                    "advect_ns_per_particle": 1e9 * mean("particle_advect_seconds") / particles,
                    "sort_ns_per_particle": 1e9 * mean("particle_sort_seconds") / particles,
                    "control_ns_per_particle": 1e9 * mean("particle_control_seconds") / particles,
                    "weights_us_per_cell": 1e6 * mean("particle_weights_seconds") / cells,
                    "assembly_s": mean("assembly_seconds"),
                    "amg_s": mean("preconditioner_seconds"),
                    "solve_s": mean("solve_seconds"),
                    "step_s": step_seconds,
                    "particle_share": particle_work / step_seconds,
                    "peak_MB": s[-1]["peak_memory_MB"],
                }
                rows.append(row)
                print(", ".join("%s %s" % (k, ("%.4g" % v) if isinstance(v, float) else v)
                                for k, v in row.items()), flush=True)
    os.makedirs(a.out, exist_ok=True)
    statistics.write_csv(os.path.join(a.out, "particles.csv"), rows)
    statistics.write_markdown(
        os.path.join(a.out, "particles-table.md"),
        ["element", "cells", "particles", "advection ns/particle", "sorting ns/particle",
         "population control ns/particle", "weights us/cell", "assembly s", "AMG s", "solve s",
         "step s", "particle share", "peak MB"],
        [[r["element"], "%d" % r["cells"], "%.0f" % r["particles"],
          "%.0f" % r["advect_ns_per_particle"], "%.0f" % r["sort_ns_per_particle"],
          "%.0f" % r["control_ns_per_particle"], "%.1f" % r["weights_us_per_cell"],
          "%.3f" % r["assembly_s"], "%.3f" % r["amg_s"], "%.3f" % r["solve_s"],
          "%.3f" % r["step_s"], "%.0f%%" % (100 * r["particle_share"]), "%.0f" % r["peak_MB"]]
         for r in rows])
    print("wrote", os.path.join(a.out, "particles.csv"))


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Cost of the particle work against the Stokes solve, next to deal.II's floor.

Runs the sinking block (2D, 25 random particles per cell) and the sinking
sphere (3D, 27 random per cell; 64 for Q2-P1disc with reduced-bicubic
weights, which need 51) on a few mesh sizes, both elements with their
default weights (for Q2-P1disc bilinear with the coefficient
reconstruction) and, for Q2-P1disc, the --q2-weights given besides (by
default reduced-bicubic alone, the earlier default), on 1 and 2 ranks, and
reports per time step (mean over steps 2..N): advection (RK2: velocity
evaluation and position updates) and sorting in ns per particle, next to
deal.II's floor measured in the same run on the same particles
(`Particles/Measure floor`: a plain forward Euler step with FEPointEvaluation
and ParticleHandler's sort, on a copy), population control in ns per
particle, weight fitting in microseconds per cell, the Stokes assembly, AMG
set-up and solve, and the particle share of the step (the floor's own time
excluded). Times are those of the slowest rank, per particle of all ranks.

  /usr/bin/python3 contrib/benchmark_particles.py [--steps 6] [--dims 2 3]
        [--ranks 1 2] [--elements Q1-P0 Q2-P1disc] [--out doc/benchmarks]
        [--sizes-2d 64 110 200] [--sizes-3d-q1 16 24] [--sizes-3d-q2 8 12]
        [--q2-weights automatic reduced-bicubic]

writes particles.csv and particles-table.md into --out.
"""

import os
import sys
import tempfile

from strata_tools import ROOT, options, run, statistics

PRM = {2: os.path.join(ROOT, "prm", "sinking-block.prm"),
       3: os.path.join(ROOT, "prm", "benchmarks", "sinking-sphere-3d.prm")}


def per_cell(dim, weights):
    return 25 if dim == 2 else (64 if weights == "reduced-bicubic" else 27)


def weights_label(element, weights):
    if weights != "automatic":
        return weights
    return "bilinear" if element == "Q1-P0" else "bilinear + reconstruction"


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA, prm=None)
    ap.add_argument("--steps", type=int, default=6)
    ap.add_argument("--dims", type=int, nargs="+", default=[2, 3])
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--sizes-2d", type=int, nargs="+", default=[64, 110, 200],
                    help="cells per direction in 2D: 25 n^2 ~ 1e5, 3e5, 1e6 particles")
    ap.add_argument("--sizes-3d-q1", type=int, nargs="+", default=[16, 24],
                    help="cells per direction in 3D, Q1-P0: 27 n^3 ~ 1.1e5, 3.7e5")
    ap.add_argument("--sizes-3d-q2", type=int, nargs="+", default=[8, 12],
                    help="cells per direction in 3D, Q2-P1disc: 27 n^3 ~ 1.4e4, 4.7e4 "
                         "(64 n^3 with reduced-bicubic)")
    ap.add_argument("--q2-weights", nargs="+", default=["automatic", "reduced-bicubic"],
                    help="'Particles/Weights' of the Q2-P1disc runs (automatic: the default)")
    ap.add_argument("--elements", nargs="+", default=["Q1-P0", "Q2-P1disc"])
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for dim in a.dims:
            for element in a.elements:
                sizes = a.sizes_2d if dim == 2 else (
                    a.sizes_3d_q1 if element == "Q1-P0" else a.sizes_3d_q2)
                schemes = a.q2_weights if element == "Q2-P1disc" else ["automatic"]
                for n in sizes:
                    for weights in schemes:
                        for np in a.ranks:
                            rows.append(measure(strata, tmp, a.steps, dim, element, weights,
                                                n, np))
    os.makedirs(a.out, exist_ok=True)
    statistics.write_csv(os.path.join(a.out, "particles.csv"), rows)
    statistics.write_markdown(
        os.path.join(a.out, "particles-table.md"),
        ["dim", "element", "weights", "ranks", "cells", "particles", "advection ns/particle",
         "sorting ns/particle", "floor Euler ns/particle", "floor sort ns/particle",
         "(advection + sorting) / floor", "population control ns/particle",
         "weights us/cell", "solve s", "step s", "particle share", "peak MB"],
        [["%d" % r["dim"], r["element"], r["weights"], "%d" % r["ranks"], "%d" % r["cells"],
          "%.0f" % r["particles"], "%.0f" % r["advect_ns_per_particle"],
          "%.0f" % r["sort_ns_per_particle"], "%.0f" % r["floor_euler_ns_per_particle"],
          "%.0f" % r["floor_sort_ns_per_particle"], "%.2f" % r["advect_sort_over_floor"],
          "%.0f" % r["control_ns_per_particle"], "%.1f" % r["weights_us_per_cell"],
          "%.3f" % r["solve_s"], "%.3f" % r["step_s"],
          "%.0f%%" % (100 * r["particle_share"]), "%.0f" % r["peak_MB"]]
         for r in rows])
    print("wrote", os.path.join(a.out, "particles.csv"))


def measure(strata, tmp, n_steps, dim, element, weights, n, np):
    s = strata.statistics(os.path.join(tmp, "run"), [
        "Discretization/Stokes element=" + element,
        "Geometry/Cells per direction=%s" % ", ".join([str(n)] * dim),
        "Geometry/Global refinement=0",
        "Particles/Particles per cell=%d" % per_cell(dim, weights),
        "Particles/Weights=" + weights,
        "Particles/Initial layout=random", "Particles/Measure floor=true",
        "Time/Maximum number of steps=%d" % n_steps, "Time/End time=0"],
        prm=PRM[dim], np=np, fields=False)
    steps = s[2:]

    def mean(key):
        return sum(r[key] for r in steps) / len(steps)

    floor_s = mean("particle_floor_euler_seconds") + mean("particle_floor_sort_seconds")
    step_s = (s[-1]["wall_seconds"] - s[1]["wall_seconds"]) / (len(s) - 2) - floor_s
    particles = mean("particles")
    cells = n ** dim
    particle_work = (mean("particle_advect_seconds") + mean("particle_sort_seconds")
                     + mean("particle_control_seconds") + mean("particle_weights_seconds"))
    ns = lambda key: 1e9 * mean(key) / particles  # noqa: E731
    row = {
        "dim": dim, "element": element, "weights": weights_label(element, weights), "ranks": np, "cells": cells, "dofs": s[-1]["dofs"],
        "particles": particles,
        "advect_ns_per_particle": ns("particle_advect_seconds"),
        "sort_ns_per_particle": ns("particle_sort_seconds"),
        "floor_euler_ns_per_particle": ns("particle_floor_euler_seconds"),
        "floor_sort_ns_per_particle": ns("particle_floor_sort_seconds"),
        "advect_sort_over_floor": (mean("particle_advect_seconds")
                                   + mean("particle_sort_seconds")) / floor_s,
        "control_ns_per_particle": ns("particle_control_seconds"),
        "weights_us_per_cell": 1e6 * mean("particle_weights_seconds") / cells,
        "assembly_s": mean("assembly_seconds"),
        "amg_s": mean("preconditioner_seconds"),
        "solve_s": mean("solve_seconds"),
        "step_s": step_s,
        "particle_share": particle_work / step_s,
        "peak_MB": s[-1]["peak_memory_MB"],
    }
    print(", ".join("%s %s" % (k, ("%.4g" % v) if isinstance(v, float) else v)
                    for k, v in row.items()), flush=True)
    return row


if __name__ == "__main__":
    sys.exit(main())

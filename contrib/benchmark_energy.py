#!/usr/bin/env python3
"""Cost of a time step with temperature and particles, at two resolutions:
the crystal scene (prm/crystals.prm, 16 particles per cell, Q2-P1disc with
a Q2 temperature) for --steps steps after the crystals are released, split
into Stokes (assembly, preconditioner, solve), temperature and particle work
(advection, sorting, population control, weights).

  /usr/bin/python3 contrib/benchmark_energy.py [--refinements 4 5] [--steps 40]
        [--temperature output/blankenbach-1b/temperature.csv] [--out doc/benchmarks]

The temperature file must come from a run on the finest mesh used
(prm/blankenbach-1b.prm writes one at refinement 5). Writes
energy-cost.csv and energy-cost-table.md. One rank; wall-clock seconds on
this machine, to compare within the table only.
"""

import os
import sys
import tempfile

from strata_tools import ROOT, options, run, statistics


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA, prm=None)
    ap.add_argument("--refinements", type=int, nargs="+", default=[4, 5])
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--temperature",
                    default=os.path.join(ROOT, "output", "blankenbach-1b", "temperature.csv"))
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    a = ap.parse_args()
    strata = run.Strata.from_args(a, prm=os.path.join(ROOT, "prm", "crystals.prm"))
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for r in a.refinements:
            stats = strata.statistics(os.path.join(tmp, "r%d" % r), [
                "Geometry/Global refinement=%d" % r,
                "Temperature/Initial temperature file=" + os.path.abspath(a.temperature),
                "Time/End time=0", "Time/Maximum number of steps=%d" % a.steps],
                fields=False)[1:]
            n = len(stats)
            mean = lambda f: sum(f(s) for s in stats) / n  # noqa: E731
            stokes = mean(lambda s: s["assembly_seconds"] + s["preconditioner_seconds"] +
                          s["solve_seconds"])
            heat = mean(lambda s: s["temperature_seconds"])
            part = mean(lambda s: s["particle_advect_seconds"] + s["particle_sort_seconds"] +
                        s["particle_control_seconds"] + s["particle_weights_seconds"])
            step = (stats[-1]["wall_seconds"] - stats[0]["wall_seconds"]) / (n - 1)
            row = {"cells": "%d x %d" % (2 ** r, 2 ** r), "dofs": int(stats[-1]["dofs"]),
                   "particles": int(stats[-1]["particles"]), "steps": n,
                   "stokes_s": stokes, "temperature_s": heat, "particles_s": part,
                   "step_s": step, "outer_iterations": mean(lambda s: s["outer_iterations"]),
                   "temperature_iterations": mean(lambda s: s["temperature_iterations"])}
            rows.append(row)
            print(row, flush=True)
    os.makedirs(a.out, exist_ok=True)
    statistics.write_csv(os.path.join(a.out, "energy-cost.csv"), rows)
    statistics.write_markdown(
        os.path.join(a.out, "energy-cost-table.md"),
        ["cells", "Stokes DoFs", "particles", "Stokes s/step", "temperature s/step",
         "particles s/step", "whole step s", "Stokes : temperature : particles", "FGMRES it.",
         "GMRES it. (T)"],
        [[x["cells"], "%d" % x["dofs"], "%d" % x["particles"], "%.4f" % x["stokes_s"],
          "%.4f" % x["temperature_s"], "%.4f" % x["particles_s"], "%.4f" % x["step_s"],
          "%.0f%% : %.0f%% : %.0f%%" % (100 * x["stokes_s"] / x["step_s"],
                                        100 * x["temperature_s"] / x["step_s"],
                                        100 * x["particles_s"] / x["step_s"]),
          "%.1f" % x["outer_iterations"], "%.1f" % x["temperature_iterations"]] for x in rows])
    print("wrote", os.path.join(a.out, "energy-cost-table.md"))


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Parallel costs on 1 and 2 ranks (and more, oversubscribed, for
correctness only): what each phase of a step costs per rank, and how much
of a rank's DoFs are ghosts (the halo exchange). The input of
doc/scaling.md.

  /usr/bin/python3 contrib/benchmark_scaling.py [--ranks 1 2] [--check-ranks 4 8]
      [--quick] [--out doc/benchmarks]

Cases (one MPI rank per core; the seconds of --ranks compare within one
run of this script):
  solcx-256    2D SolCx, Q2-P1disc, 256^2 cells (722,946 DoFs), one solve
  sphere-16    3D sinking sphere, Q2-P1disc, 16^3 cells (124,195 DoFs), one solve
  block-128    2D sinking block with particles, Q2-P1disc, 128^2 cells,
               16 particles per cell, 5 steps (particle costs)
--check-ranks runs the small versions (SolCx 64^2, sphere 8^3, block 32^2)
on more ranks than cores and compares vrms with one rank's: they agree to
the solver tolerance or the script says which did not. --quick runs the
small versions only. Writes scaling.csv and scaling-table.md into --out.
"""

import os
import re
import sys
import tempfile

from strata_tools import ROOT, options, run, statistics

PRM = os.path.join(ROOT, "prm")
# name: (prm, sets of the full case, sets of the small one).
CASES = {
    "solcx-256": (os.path.join(PRM, "benchmarks", "solcx.prm"),
                  ["Geometry/Global refinement=8", "Stokes solver/Relative tolerance=1e-8"],
                  ["Geometry/Global refinement=6", "Stokes solver/Relative tolerance=1e-8"]),
    "sphere-16": (os.path.join(PRM, "benchmarks", "sinking-sphere-3d.prm"),
                  ["Geometry/Global refinement=4"],
                  ["Geometry/Global refinement=3"]),
    "block-128": (os.path.join(PRM, "sinking-block.prm"),
                  ["Geometry/Cells per direction=128, 128", "Geometry/Global refinement=0",
                   "Time/Maximum number of steps=5", "Time/End time=0"],
                  ["Geometry/Cells per direction=32, 32", "Geometry/Global refinement=0",
                   "Time/Maximum number of steps=5", "Time/End time=0"]),
}
PHASES = ["setup_seconds", "assembly_seconds", "preconditioner_seconds", "solve_seconds",
          "particle_advect_seconds", "particle_sort_seconds", "particle_control_seconds",
          "particle_weights_seconds", "wall_seconds"]
PARTITION = re.compile(r"Partition: owned DoFs per rank (\d+) to (\d+), ghost DoFs per rank "
                       r"(\d+) to (\d+) \(at most ([0-9.]+)% of the rank's owned\)")


def one_run(strata, prm, sets, np, tmp):
    out = os.path.join(tmp, "run")
    p = strata.run(sets + ["Output directory=" + out, "Output/Write fields=false"], prm, np)
    rows = statistics.read(out)
    row = {"ranks": np, "dofs": rows[-1]["dofs"], "steps": len(rows),
           "outer_iterations": sum(r["outer_iterations"] for r in rows),
           "vrms": rows[-1]["vrms"], "particles": rows[-1].get("particles", 0)}
    for c in PHASES:
        if c == "setup_seconds":
            row[c] = rows[0].get(c, 0.)
        elif c == "wall_seconds":
            row[c] = rows[-1][c]
        else:
            row[c] = sum(r.get(c, 0.) for r in rows)
    m = PARTITION.search(p.stdout)
    row["ghost_max"] = int(m.group(4)) if m else 0
    row["ghost_share"] = float(m.group(5)) if m else 0.
    return row


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA, prm=None)
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--check-ranks", type=int, nargs="*", default=[4, 8],
                    help="rank counts of the correctness runs (none: skip them)")
    ap.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    ap.add_argument("--name", default="scaling")
    a = ap.parse_args()
    strata = run.Strata.from_args(a)

    rows, failures = [], 0
    with tempfile.TemporaryDirectory() as tmp:
        for name in a.cases:
            prm, full, small = CASES[name]
            sizes = [("small", small)] if a.quick else [("full", full)]
            for size, sets in sizes:
                base = None
                for np in a.ranks:
                    row = one_run(strata, prm, sets, np, tmp)
                    row.update(case=name, size=size)
                    base = base or row
                    row["efficiency"] = base["wall_seconds"] / (np * row["wall_seconds"])
                    rows.append(row)
                    print("%-10s %-5s %d rank(s): %8d DoFs, %4d outer, wall %.2f s (efficiency "
                          "%.2f), assembly %.2f, AMG %.2f, solve %.2f, particles %.2f s, ghosts "
                          "%.1f%%, vrms %.8g"
                          % (name, size, np, row["dofs"], row["outer_iterations"],
                             row["wall_seconds"], row["efficiency"], row["assembly_seconds"],
                             row["preconditioner_seconds"], row["solve_seconds"],
                             sum(row[c] for c in PHASES if c.startswith("particle")),
                             row["ghost_share"], row["vrms"]), flush=True)
            # More ranks than cores: correctness only (vrms against 1 rank).
            one = one_run(strata, prm, small, 1, tmp) if a.check_ranks else None
            for np in a.check_ranks:
                row = one_run(strata, prm, small, np, tmp)
                agree = abs(row["vrms"] / one["vrms"] - 1)
                ok = agree <= 1e-6
                failures += not ok
                print("%-10s small %d rank(s), oversubscribed: vrms %.10g against %.10g on 1 "
                      "rank (%.1e)%s" % (name, np, row["vrms"], one["vrms"], agree,
                                         "" if ok else " DIFFERS"), flush=True)

    os.makedirs(a.out, exist_ok=True)
    fields = ["case", "size", "ranks", "dofs", "steps", "outer_iterations", "vrms", "particles",
              "efficiency", "ghost_max", "ghost_share"] + PHASES
    statistics.write_csv(os.path.join(a.out, a.name + ".csv"), rows, fields)
    statistics.write_markdown(
        os.path.join(a.out, a.name + "-table.md"),
        ["case", "ranks", "DoFs", "outer", "assembly s", "AMG s", "solve s", "particles s",
         "wall s", "efficiency", "ghost DoFs (max per rank)", "ghosts / owned"],
        [[r["case"], "%d" % r["ranks"], "%d" % r["dofs"], "%d" % r["outer_iterations"],
          "%.2f" % r["assembly_seconds"], "%.2f" % r["preconditioner_seconds"],
          "%.2f" % r["solve_seconds"],
          "%.2f" % sum(r[c] for c in PHASES if c.startswith("particle")),
          "%.2f" % r["wall_seconds"], "%.2f" % r["efficiency"], "%d" % r["ghost_max"],
          "%.1f%%" % r["ghost_share"]] for r in rows])
    print("wrote", os.path.join(a.out, a.name + ".csv"), "and", a.name + "-table.md")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

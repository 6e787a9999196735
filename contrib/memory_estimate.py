#!/usr/bin/env python3
"""The memory estimate Strata makes before a run (the start-up line,
'estimated memory X GB of Y GB available per rank') against the peak
resident memory the run reaches (peak_memory_MB in statistics.csv, the
largest VmHWM over the ranks), for a set of scenes; prints a Markdown table
for doc/memory.md.

  /usr/bin/python3 contrib/memory_estimate.py [--strata build/strata] [--quick | --validation]
"""

import os
import re
import sys
import tempfile
import time

from strata_tools import ROOT, options, run, statistics

ONE_STEP = ["Time/Maximum number of steps=1", "Time/End time=0", "Output/Write fields=false"]

# (label, prm, ranks, settings)
SCENES = [
    ("sinking block, Q2-P1disc, 16 per cell, r = 6", "prm/sinking-block.prm", 1,
     ["Geometry/Global refinement=6"]),
    ("sinking block, r = 7", "prm/sinking-block.prm", 1, ["Geometry/Global refinement=7"]),
    ("sinking block, r = 7, 2 ranks", "prm/sinking-block.prm", 2,
     ["Geometry/Global refinement=7"]),
    ("extension, Q1-P0, 16 per cell, 8 properties, r = 6", "prm/extension.prm", 1,
     ["Geometry/Global refinement=6"]),
    ("SolCx, Q2-P1disc, Gauss points, r = 8", "prm/benchmarks/solcx.prm", 1,
     ["Geometry/Global refinement=8"]),
    ("SolCx, Q1-P0, Gauss points, r = 9", "prm/benchmarks/solcx.prm", 1,
     ["Geometry/Global refinement=9", "Discretization/Stokes element=Q1-P0"]),
    ("crystals, Q2-P1disc + temperature Q2, r = 7", "prm/crystals.prm", 1,
     ["Geometry/Global refinement=7", "Temperature/Initial temperature file=",
      "Temperature/Initial temperature=1 - y"]),
    ("folding, refinement regions", "prm/folding.prm", 1, []),
    ("manufactured 3D, Q2-P1disc, r = 4", "prm/benchmarks/manufactured-3d.prm", 1,
     ["Geometry/Global refinement=4"]),
    ("manufactured 3D, Q1-P0, r = 5", "prm/benchmarks/manufactured-3d.prm", 1,
     ["Geometry/Global refinement=5", "Discretization/Stokes element=Q1-P0"]),
    ("Jaumann rotation 3D, particles, r = 3", "prm/jaumann-rotation-3d.prm", 1,
     ["Geometry/Global refinement=3"]),
]
# Not used to fit the factors of source/memory_estimate.cc: they check it.
VALIDATION = [
    ("sinking block, r = 8", "prm/sinking-block.prm", 1, ["Geometry/Global refinement=8"]),
    ("Blankenbach 1a, Q2-P1disc + temperature Q2, r = 7", "prm/blankenbach-1a.prm", 1,
     ["Geometry/Global refinement=7"]),
    ("extension, r = 7, 2 ranks", "prm/extension.prm", 2, ["Geometry/Global refinement=7"]),
    ("SolKz, Q2-P1disc, r = 7, 2 ranks", "prm/benchmarks/solkz.prm", 2,
     ["Geometry/Global refinement=7"]),
    ("manufactured 3D, Q2-P1disc, r = 4, 2 ranks", "prm/benchmarks/manufactured-3d.prm", 2,
     ["Geometry/Global refinement=4"]),
]
QUICK = {0, 3, 4, 8}


def measure(strata, prm, np, sets):
    """Run one step of @p prm on @p np ranks (a run.Strata); the estimate
    of its start-up line and the measured peak."""
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.time()
        p = strata.run(sets + ONE_STEP + ["Output directory=" + tmp],
                       prm=os.path.join(ROOT, prm), np=np)
        rows = statistics.read(tmp)
    setup = run.setup_line(p.stdout)
    m = re.search(r"estimated memory ([0-9.e+]+) GB of ([0-9.e+]+) GB", setup)
    cells = re.search(r"(\d+) cells, (\d+) DoFs", setup)
    particles = re.search(r"(\d+) particles", setup)
    temperature = re.search(r"temperature Q\d \((\d+) DoFs\)", setup)
    return {"estimate_MB": float(m.group(1)) * 1e3,
            "peak_MB": max(r["peak_memory_MB"] for r in rows) * 1.048576,
            "cells": int(cells.group(1)), "dofs": int(cells.group(2)),
            "particles": int(particles.group(1)) if particles else 0,
            "temperature_dofs": int(temperature.group(1)) if temperature else 0,
            "seconds": time.time() - t0}


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA, prm=None, np=None)
    ap.add_argument("--quick", action="store_true", help="four scenes only")
    ap.add_argument("--validation", action="store_true",
                    help="the scenes not used to fit the factors")
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    print("| scene | ranks | cells | Stokes DoFs | temperature DoFs | particles "
          "| estimated MB per rank | measured peak MB | estimate / peak |")
    print("|---|---|---|---|---|---|---|---|---|")
    for i, (label, prm, np, sets) in enumerate(VALIDATION if a.validation else SCENES):
        if a.quick and i not in QUICK:
            continue
        r = measure(strata, prm, np, sets)
        print("| %s | %d | %d | %d | %d | %d | %.0f | %.0f | %.2f |" % (
            label, np, r["cells"], r["dofs"], r["temperature_dofs"], r["particles"],
            r["estimate_MB"], r["peak_MB"], r["estimate_MB"] / r["peak_MB"]))
        sys.stdout.flush()


if __name__ == "__main__":
    main()

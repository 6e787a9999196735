#!/usr/bin/env python3
"""Memory per particle and per DoF for a viscous, a viscoelastic-plastic
and a thermal scene, measured from the peak resident memory of runs
(statistics.csv, 'peak_memory_MB', the largest over ranks).

  /usr/bin/python3 contrib/memory_footprint.py [--out doc/memory.md] [--strata build/strata]

Each scene runs three times for one step: (refinement r, p particles per
cell), (r, 4p) and (r + 1, p). The peak memory is modelled as
M = M0 + a * particles + b * DoFs (Stokes DoFs; in the thermal scene b also
carries the temperature field, which has one DoF per velocity node), and
the three runs give a (bytes per particle) and b (bytes per DoF: matrices,
preconditioner, vectors, mesh). Also printed: the properties each particle
stores (the log's setup line), and what the scene does not store.
"""

import os
import re
import sys
import tempfile

from strata_tools import ROOT, options, run, statistics

# name, prm, refinement, particles per cell, extra settings, description
SCENES = [
    ("viscous", "sinking-block.prm", 6, 16, [], "sinking block, Q2-P1disc"),
    ("viscoelastic-plastic", "extension.prm", 5, 16, [],
     "extension, Q1-P0, Maxwell layer with yield"),
    ("thermal", "crystals.prm", 6, 16,
     ["Temperature/Initial temperature file=", "Temperature/Initial temperature=1 - y"],
     "crystals, Q2-P1disc + temperature Q2"),
]


def measure(strata, prm, sets):
    """Run one step of @p prm (a run.Strata); the peak memory, DoFs,
    particles and what the start-up line says is stored."""
    with tempfile.TemporaryDirectory() as tmp:
        p = strata.run(sets + ["Time/Maximum number of steps=1", "Time/End time=0",
                               "Output/Write fields=false", "Output directory=" + tmp], prm=prm)
        rows = statistics.read(tmp)
    setup = run.setup_line(p.stdout)
    properties = re.search(r"properties:([^)]*)\)", setup)
    temperature = re.search(r"temperature Q\d \((\d+) DoFs\)", setup)
    return {"memory": max(r["peak_memory_MB"] for r in rows), "dofs": rows[-1]["dofs"],
            "particles": rows[-1].get("particles") or 0,
            "properties": properties.group(1).split() if properties else [],
            "temperature_dofs": int(temperature.group(1)) if temperature else 0,
            "columns": set(rows[-1].keys())}


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA, prm=None)
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "memory-table.md"))
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    lines = ["| scene | Stokes DoFs | temperature DoFs | particles | properties per particle | "
             "bytes per particle | bytes per DoF | peak MB |", "|---|---|---|---|---|---|---|---|"]
    notes = []
    for name, prm, r, p, extra, description in SCENES:
        path = os.path.join(ROOT, "prm", prm)
        def one(refinement, ppc):
            return measure(strata, path, extra + ["Geometry/Global refinement=%d" % refinement,
                                                  "Particles/Particles per cell=%d" % ppc])
        base, more_particles, finer = one(r, p), one(r, 4 * p), one(r + 1, p)
        per_particle = (more_particles["memory"] - base["memory"]) * 2**20 / \
            (more_particles["particles"] - base["particles"])
        rest = (finer["memory"] - base["memory"]) * 2**20 - \
            per_particle * (finer["particles"] - base["particles"])
        per_dof = rest / (finer["dofs"] - base["dofs"])
        lines.append("| %s (%s) | %d | %d | %d | %d (%s) | %.0f | %.0f | %.0f |" % (
            name, description, base["dofs"], base["temperature_dofs"], base["particles"],
            len(base["properties"]), " ".join(base["properties"]), per_particle, per_dof,
            base["memory"]))
        stored = [c for c in ("stress_xx_mean", "temperature_mean", "plastic_strain_max")
                  if c in base["columns"]]
        notes.append("- %s: history columns in statistics.csv: %s; temperature field: %s" % (
            name, ", ".join(stored) or "none", "yes (%d DoFs)" % base["temperature_dofs"]
            if base["temperature_dofs"] else "none"))
        print(lines[-1], flush=True)
    text = "\n".join(lines + [""] + notes) + "\n"
    with open(a.out, "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())

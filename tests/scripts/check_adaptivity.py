#!/usr/bin/env python3
"""Run a scene that adapts its mesh and check, at every step, that the mesh
did adapt (cells refined and coarsened, the cell count changing) and that
no particle was lost or duplicated through the adaptations: the particle
count of each step is that of the step before plus the particles added and
split minus those removed and lost, exactly. Also that no cell fell below
a minimum count (nor above a maximum) and that every cell's weights met
their moments."""

import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run  # noqa: E402


def census(c, rows, a):
    """The particle checks of a run with particles."""
    bad = []
    for before, now in zip(rows, rows[1:]):
        expected = (before["particles"] + now["particles_added"] + now["particles_split"]
                    - now["particles_removed"] - now["particles_lost"])
        if now["particles"] != expected:
            bad.append("step %d: %d particles, expected %d" % (now["step"], now["particles"], expected))
    c.check(not bad, "every step's particles are accounted for (%d steps%s)"
            % (len(rows) - 1, "; " + ", ".join(bad[:3]) if bad else ""))
    low = min(r["particles_min_per_cell"] for r in rows)
    c.check(low >= (a.min_per_cell or 1), "fewest particles in a cell over %d steps: %d (at least %d)"
            % (len(rows), low, a.min_per_cell or 1))
    if a.max_per_cell is not None:
        high = max(r["particles_max_per_cell"] for r in rows)
        c.check(high <= a.max_per_cell, "most particles in a cell over %d steps: %d (at most %d)"
                % (len(rows), high, a.max_per_cell))
    c.check(all(r["cells_inexact_weights"] == 0 for r in rows),
            "every cell's weights met their moments")
    c.check(all(r["particles_from_layout"] == 0 for r in rows),
            "every refilled particle took its properties from a neighbour")


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--min-per-cell", type=int,
                    help="no cell below this many particles at any step (runs with particles)")
    ap.add_argument("--max-per-cell", type=int,
                    help="no cell above this many particles at any step")
    ap.add_argument("--min-adaptations", type=int, required=True,
                    help="steps whose adaptation refined or coarsened cells, at least")
    a = ap.parse_args()
    c = checks.Checks()
    with tempfile.TemporaryDirectory() as tmp:
        rows = run.Strata.from_args(a).statistics(tmp, fields=False)
    adapted = [r for r in rows if r["cells_refined"] + r["cells_coarsened"] > 0]
    c.check(len(adapted) >= a.min_adaptations,
            "%d steps adapted the mesh (at least %d)" % (len(adapted), a.min_adaptations))
    cells = sorted(set(int(r["cells"]) for r in rows))
    c.check(len(cells) > 1, "the cell count changed: %s" % cells)
    c.check(sum(r["cells_coarsened"] for r in rows) > 0 and sum(r["cells_refined"] for r in rows) > 0,
            "cells were both refined and coarsened")
    if "particles" in rows[0]:
        census(c, rows, a)
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Run a particle scene and check its census in statistics.csv at every
step: no cell below a minimum count, and (optionally) that particles left
through open faces, that cells were refilled, and that the mean count per
cell stayed below a bound (the population does not ratchet up)."""

import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run  # noqa: E402


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--min-per-cell", type=int, required=True)
    ap.add_argument("--expect-lost", action="store_true")
    ap.add_argument("--expect-added", action="store_true")
    ap.add_argument("--max-mean-per-cell", type=float,
                    help="the mean particles per cell at every step at most this")
    a = ap.parse_args()
    c = checks.Checks()
    with tempfile.TemporaryDirectory() as tmp:
        rows = run.Strata.from_args(a).statistics(tmp, fields=False)
    low = min(r["particles_min_per_cell"] for r in rows)
    c.check(low >= a.min_per_cell, "fewest particles in a cell over %d steps: %d (at least %d)"
            % (len(rows), low, a.min_per_cell))
    c.check(all(r["particles_from_layout"] == 0 for r in rows),
            "every refilled particle took its properties from a neighbour")
    c.check(all(r["cells_inexact_weights"] == 0 for r in rows),
            "every cell's weights met their moments")
    lost = sum(r["particles_lost"] for r in rows)
    added = sum(r["particles_added"] for r in rows)
    if a.expect_lost:
        c.check(lost > 0, "%d particles left through open faces" % lost)
    if a.expect_added:
        c.check(added > 0, "%d particles were added" % added)
    if a.max_mean_per_cell is not None:
        mean = max(r["particles_mean_per_cell"] for r in rows)
        c.check(mean <= a.max_mean_per_cell, "largest mean per cell over %d steps: %.2f (at most %g)"
                % (len(rows), mean, a.max_mean_per_cell))
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Run a particle scene and check its census in statistics.csv at every
step: no cell below a minimum count, and (optionally) that particles left
through open faces and that cells were refilled."""

import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import strata_run  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--strata", required=True)
    ap.add_argument("--prm", required=True)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--min-per-cell", type=int, required=True)
    ap.add_argument("--expect-lost", action="store_true")
    ap.add_argument("--expect-added", action="store_true")
    a = ap.parse_args()
    failures = 0

    def check(ok, message):
        nonlocal failures
        print(("ok   " if ok else "FAIL ") + message)
        failures += not ok

    with tempfile.TemporaryDirectory() as tmp:
        strata_run.run(a.strata, a.prm, a.np, a.mpiexec,
                       a.set + ["Output directory=" + tmp, "Output/Write fields=false"])
        rows = strata_run.read_statistics(tmp)
    low = min(r["particles_min_per_cell"] for r in rows)
    check(low >= a.min_per_cell, "fewest particles in a cell over %d steps: %d (at least %d)"
          % (len(rows), low, a.min_per_cell))
    check(all(r["particles_from_layout"] == 0 for r in rows),
          "every refilled particle took its properties from a neighbour")
    check(all(r["cells_inexact_weights"] == 0 for r in rows),
          "every cell's weights met their moments")
    lost = sum(r["particles_lost"] for r in rows)
    added = sum(r["particles_added"] for r in rows)
    if a.expect_lost:
        check(lost > 0, "%d particles left through open faces" % lost)
    if a.expect_added:
        check(added > 0, "%d particles were added" % added)
    print("%d failure(s)" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

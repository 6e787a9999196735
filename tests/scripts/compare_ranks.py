#!/usr/bin/env python3
"""Run a prm on 1 and on N ranks and compare statistics.csv step by step:
integer columns (particle census) exactly, the others to a relative
tolerance."""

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
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--exact", nargs="*", default=[], help="columns that must agree exactly")
    ap.add_argument("--close", nargs="*", default=[], help="columns compared with --tolerance")
    ap.add_argument("--tolerance", type=float, default=1e-6)
    a = ap.parse_args()
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        rows = {}
        for np in (1, a.np):
            out = os.path.join(tmp, "np%d" % np)
            strata_run.run(a.strata, a.prm, np, a.mpiexec,
                           a.set + ["Output directory=" + out, "Output/Write fields=false"])
            rows[np] = strata_run.read_statistics(out)
        one, many = rows[1], rows[a.np]
        if len(one) != len(many):
            print("FAIL %d steps on 1 rank, %d on %d ranks" % (len(one), len(many), a.np))
            return 1
        for column in a.exact + a.close:
            worst = 0.0
            for r1, rn in zip(one, many):
                if column in a.exact:
                    worst = max(worst, abs(r1[column] - rn[column]))
                else:
                    worst = max(worst, abs(r1[column] - rn[column]) / max(abs(r1[column]), 1e-300))
            limit = 0 if column in a.exact else a.tolerance
            ok = worst <= limit
            failures += not ok
            print("%s %-26s largest difference over %d steps %.3e (limit %.0e)"
                  % ("ok  " if ok else "FAIL", column, len(one), worst, limit))
    print("%d failure(s)" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

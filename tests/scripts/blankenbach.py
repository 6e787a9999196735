#!/usr/bin/env python3
"""Blankenbach et al. (1989) steady convection: run a prm to its end time
and compare Nu, Vrms, q1, q2 of the last step with the published values
(references.md).

  blankenbach.py --strata build/strata --prm prm/blankenbach-1a.prm
      --case 1a [--np 2] [--set ...] [--tolerance nusselt=0.01 vrms=0.01 ...]
      [--steady 1e-5] [--compare-np 1]

--tolerance bounds the relative error of each listed quantity; --steady
bounds the relative change of Nu and Vrms over the last 10% of the run (so
that a run that has not reached steady state fails); --compare-np runs the
same prm on that many ranks too and asserts that the values agree to 1e-6.
"""

import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import strata_run  # noqa: E402

REFERENCE = {
    "1a": {"nusselt": 4.884409, "vrms": 42.864947, "q1": 8.059384, "q2": 0.588810},
    "1b": {"nusselt": 10.534095, "vrms": 193.21454, "q1": 19.079440, "q2": 0.722751},
}


def run(a, np_, tmp, name):
    out = os.path.join(tmp, name)
    strata_run.run(a.strata, a.prm, np_, a.mpiexec, a.set + ["Output directory=" + out])
    return strata_run.read_statistics(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--strata", required=True)
    ap.add_argument("--prm", required=True)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--case", choices=sorted(REFERENCE), required=True)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--tolerance", nargs="+", default=[], help="quantity=relative error")
    ap.add_argument("--steady", type=float, default=1e-5)
    ap.add_argument("--compare-np", type=int)
    a = ap.parse_args()
    ref = REFERENCE[a.case]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        rows = run(a, a.np, tmp, "a")
        last = rows[-1]
        for k, v in ref.items():
            print("%-8s %.6f  (Blankenbach %s: %.6f, relative error %.2e)"
                  % (k, last[k], a.case, v, abs(last[k] / v - 1)))
        for item in a.tolerance:
            k, tol = item.split("=")
            e = abs(last[k] / ref[k] - 1)
            if e > float(tol):
                failures.append("%s off by %.2e (tolerance %s)" % (k, e, tol))
        tail = [r for r in rows if r["time"] >= 0.9 * last["time"]]
        for k in ("nusselt", "vrms"):
            change = abs(tail[-1][k] - tail[0][k]) / abs(tail[-1][k])
            print("%s changed by %.2e over the last 10%% of the run" % (k, change))
            if change > a.steady:
                failures.append("%s not steady: changed by %.2e (tolerance %g)" % (k, change, a.steady))
        print("steps %d, wall %.1f s" % (last["step"], last["wall_seconds"]))
        if a.compare_np:
            other = run(a, a.compare_np, tmp, "b")[-1]
            for k in ref:
                d = abs(other[k] / last[k] - 1)
                print("%s on %d vs %d ranks: relative difference %.2e" % (k, a.compare_np, a.np, d))
                if d > 1e-6:
                    failures.append("%s differs between %d and %d ranks by %.2e" % (k, a.np, a.compare_np, d))
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

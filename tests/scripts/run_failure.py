#!/usr/bin/env python3
"""A run that fails for a numerical reason stops with one clear message:
exit status 3, the step, the field and the place named, no backtrace and
no MPI abort noise, and the statistics of the steps before it kept.

  run_failure.py --strata build/strata --prm P [--np 2] --set ... --expect TEXT ...
"""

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
    ap.add_argument("--expect", nargs="+", required=True)
    a = ap.parse_args()
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        r = strata_run.run(a.strata, a.prm, a.np, a.mpiexec, a.set + ["Output directory=" + tmp],
                           check=False)
        text = r.stdout + r.stderr
        print(text[-2000:])
        if r.returncode != 3:
            failures.append("exit status %d, expected 3" % r.returncode)
        for e in a.expect:
            if e not in text:
                failures.append("message lacks '%s'" % e)
        for noise in ("Traceback", "backtrace", "MPI_ABORT", "Stacktrace", "--------------------------------------------------------\nAn error occurred"):
            if noise in text:
                failures.append("output has '%s'" % noise)
        if text.count("the run stopped") != 1:
            failures.append("the message appears %d times, expected once" % text.count("the run stopped"))
        if not os.path.exists(os.path.join(tmp, "parameters.prm")):
            failures.append("parameters.prm was not written")
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

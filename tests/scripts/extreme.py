#!/usr/bin/env python3
"""One case of the stability tests at extreme parameters (doc/extremes.md):
the run either converges to the expected answer or stops with a clear
message naming the cause -- no NaN or Inf in its output, no hang, no crash.

  extreme.py --strata build/strata --prm P [--np 2] [--set ...]
             [--check EXPR ...] [--stop TEXT ...] [--timeout 300]

--check EXPR: the run must finish (exit 0) and every expression be true
  over its statistics (names as in strata_run.evaluate: rows, first, last,
  col(name), math; e.g. "last['u_L2'] / last['vrms'] < 1e-3").
--expect-output TEXT: with --check, text the output must contain (e.g. a
  note that the time step was capped).
--stop TEXT: the run must stop with a user or run error (exit 2 or 3)
  whose message contains every TEXT.
Both: either outcome passes (for cases where converging and stopping with
a reason are both right, e.g. an iterative solver at a contrast of 1e10),
and the outcome is printed for the table in doc/extremes.md.
Always: no backtrace or MPI abort noise, an exit status of 0, 2 or 3 (never
an uncaught exception or a signal), no NaN or Inf in statistics.csv or the
other tables the run wrote, and the run ends within --timeout seconds.
"""

import argparse
import glob
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import strata_run  # noqa: E402

NOISE = ("Traceback", "backtrace", "MPI_ABORT", "Stacktrace", "An error occurred in line",
         "Segmentation fault", "terminate called")


def non_finite_cells(path):
    """Cells of a CSV table that read as NaN or Inf."""
    bad = []
    with open(path) as f:
        header = f.readline().strip().split(",")
        for line_number, line in enumerate(f, start=2):
            for name, v in zip(header, line.strip().split(",")):
                if v.strip().lower().lstrip("+-") in ("nan", "inf", "infinity"):
                    bad.append("%s line %d column %s" % (os.path.basename(path), line_number, name))
    return bad


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--strata", required=True)
    ap.add_argument("--prm", required=True)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--check", action="extend", nargs="+", default=[])
    ap.add_argument("--stop", nargs="+", default=[])
    ap.add_argument("--expect-output", nargs="+", default=[],
                    help="text the output of a converged run must contain")
    ap.add_argument("--timeout", type=float, default=300)
    a = ap.parse_args()
    if not a.check and not a.stop:
        ap.error("give --check (must converge), --stop (must stop), or both (either)")
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        cmd = strata_run.command(a.strata, a.prm, a.np, a.mpiexec,
                                 a.set + ["Output directory=" + tmp])
        try:
            r = subprocess.run(cmd, capture_output=True, text=True,
                               env=strata_run.environment(), timeout=a.timeout)
        except subprocess.TimeoutExpired as e:
            out = (e.stdout or b"").decode(errors="replace") if isinstance(e.stdout, bytes) \
                else (e.stdout or "")
            print(out[-2000:])
            print("FAIL: no result after %.0f s (a hang, or a case too slow for the test)"
                  % a.timeout)
            return 1
        text = r.stdout + r.stderr
        print(text[-2500:])
        for noise in NOISE:
            if noise in text:
                failures.append("output has '%s'" % noise)
        for table in glob.glob(os.path.join(tmp, "*.csv")):
            bad = non_finite_cells(table)
            if bad:
                failures.append("NaN or Inf in the output: " + "; ".join(bad[:5]))
        outcome = None
        if r.returncode == 0 and a.check:
            rows = strata_run.read_statistics(tmp)
            for expr in a.check:
                try:
                    value = strata_run.evaluate(expr, rows)
                except Exception as e:
                    failures.append("check '%s' could not be evaluated: %s" % (expr, e))
                    continue
                print("%s %s" % ("ok  " if value else "FAIL", expr))
                if not value:
                    failures.append("check '%s' is false" % expr)
            for t in a.expect_output:
                ok = t in text
                print("%s output says '%s'" % ("ok  " if ok else "FAIL", t))
                if not ok:
                    failures.append("the output lacks '%s'" % t)
            outcome = "converged"
        elif r.returncode in (2, 3) and a.stop:
            message = next((l for l in text.splitlines() if l.startswith("strata:")), "")
            for t in a.stop:
                if t not in text:
                    failures.append("the message lacks '%s'" % t)
            outcome = "stopped: " + message
        else:
            failures.append("exit status %d: expected %s" % (
                r.returncode, " or ".join(x for x in ["0 (converged)" if a.check else "",
                                                      "2 or 3 (stopped with a message)"
                                                      if a.stop else ""] if x)))
        if outcome:
            print("outcome: " + outcome)
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""One case of the stability tests at extreme parameters (doc/extremes.md):
the run either converges to the expected answer or stops with a clear
message naming the cause -- no NaN or Inf in its output, no hang, no crash.

  extreme.py --strata build/strata --prm P [--np 2] [--set ...]
             [--check EXPR ...] [--stop TEXT ...] [--timeout 300]

--check EXPR: the run must finish (exit 0) and every expression be true
  over its statistics (names as in strata_tools.statistics.evaluate: rows, first, last,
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

import glob
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run, statistics  # noqa: E402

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
    ap = options.parser(__doc__)
    ap.add_argument("--check", action="extend", nargs="+", default=[])
    ap.add_argument("--stop", nargs="+", default=[])
    ap.add_argument("--expect-output", nargs="+", default=[],
                    help="text the output of a converged run must contain")
    ap.add_argument("--timeout", type=float, default=300)
    a = ap.parse_args()
    if not a.check and not a.stop:
        ap.error("give --check (must converge), --stop (must stop), or both (either)")
    c = checks.Checks()
    with tempfile.TemporaryDirectory() as tmp:
        try:
            r = run.Strata.from_args(a).run(["Output directory=" + tmp], check=False,
                                            timeout=a.timeout)
        except run.StrataTimeout as e:
            print(e.stdout[-2000:])
            print("FAIL: no result after %.0f s (a hang, or a case too slow for the test)"
                  % a.timeout)
            return 1
        text = r.stdout + r.stderr
        print(text[-2500:])
        for noise in NOISE:
            if noise in text:
                c.fail("output has '%s'" % noise)
        for table in glob.glob(os.path.join(tmp, "*.csv")):
            bad = non_finite_cells(table)
            if bad:
                c.fail("NaN or Inf in the output: " + "; ".join(bad[:5]))
        outcome = None
        if r.returncode == 0 and a.check:
            rows = statistics.read(tmp)
            for expr in a.check:
                try:
                    value = statistics.evaluate(expr, rows)
                except Exception as e:
                    c.fail("check '%s' could not be evaluated: %s" % (expr, e))
                    continue
                print("%s %s" % ("ok  " if value else "FAIL", expr))
                if not value:
                    c.fail("check '%s' is false" % expr)
            for t in a.expect_output:
                ok = t in text
                print("%s output says '%s'" % ("ok  " if ok else "FAIL", t))
                if not ok:
                    c.fail("the output lacks '%s'" % t)
            outcome = "converged"
        elif r.returncode in (2, 3) and a.stop:
            message = run.message(text)
            for t in a.stop:
                if t not in text:
                    c.fail("the message lacks '%s'" % t)
            outcome = "stopped: " + message
        else:
            c.fail("exit status %d: expected %s" % (
                r.returncode, " or ".join(x for x in ["0 (converged)" if a.check else "",
                                                      "2 or 3 (stopped with a message)"
                                                      if a.stop else ""] if x)))
        if outcome:
            print("outcome: " + outcome)
    return c.finish(count=False)


if __name__ == "__main__":
    sys.exit(main())

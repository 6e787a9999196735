#!/usr/bin/env python3
"""A run that fails for a numerical reason stops with one clear message:
exit status 3, the step, the field and the place named, no backtrace and
no MPI abort noise, and the statistics of the steps before it kept.

  run_failure.py --strata build/strata --prm P [--np 2] --set ... --expect TEXT ...
      [--stop-step LO HI]

--stop-step: the message's "(step N" must have LO <= N <= HI (a stop whose
step depends on the round-off that seeds an instability).
"""

import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run  # noqa: E402

NOISE = ("Traceback", "backtrace", "MPI_ABORT", "Stacktrace",
         "--------------------------------------------------------\nAn error occurred")


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--expect", nargs="+", required=True)
    ap.add_argument("--stop-step", type=int, nargs=2, metavar=("LO", "HI"))
    a = ap.parse_args()
    c = checks.Checks()
    with tempfile.TemporaryDirectory() as tmp:
        r = run.Strata.from_args(a).run(["Output directory=" + tmp], check=False)
        text = r.stdout + r.stderr
        print(text[-2000:])
        if r.returncode != 3:
            c.fail("exit status %d, expected 3" % r.returncode)
        for e in a.expect:
            if e not in text:
                c.fail("message lacks '%s'" % e)
        if a.stop_step:
            m = re.search(r"\(step (\d+)", text)
            if not m:
                c.fail("message names no step")
            elif not a.stop_step[0] <= int(m.group(1)) <= a.stop_step[1]:
                c.fail("stopped at step %s, expected %d to %d" % (m.group(1), *a.stop_step))
        for noise in NOISE:
            if noise in text:
                c.fail("output has '%s'" % noise)
        if text.count("the run stopped") != 1:
            c.fail("the message appears %d times, expected once" % text.count("the run stopped"))
        if not os.path.exists(os.path.join(tmp, "parameters.prm")):
            c.fail("parameters.prm was not written")
    return c.finish(count=False)


if __name__ == "__main__":
    sys.exit(main())

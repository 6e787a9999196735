#!/usr/bin/env python3
"""A run too large for the memory available is refused at once, with the
estimate, before the mesh is allocated; a run that fits says how much it
expects to use.

  - under an address-space limit (prlimit --as, as `ulimit -v` sets it),
    'Geometry/Global refinement = 12' in 2D: exit status 2 within
    --max-seconds, one message naming the parameter, the estimate and the
    limit, no p4est abort or backtrace;
  - 'Cells per direction = 100000, 100000' (under the same limit): exit
    status 2 naming it;
  - with --oom-set, --no-memory-check and a lower limit: an allocation
    fails, and the run stops with 'the run stopped: out of memory' (exit
    status 3), not as an internal error;
  - the scene as given under the same limit: runs (exit 0), and its
    start-up line says 'estimated memory X GB of Y GB available', with the
    estimate within --factor of the measured peak_memory_MB.

  memory_limit.py --strata build/strata --prm P [--np 2] --limit-gb 3 --set ...
"""

import os
import re
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, folders, options, run, statistics  # noqa: E402

NOISE = ("Abort", "malloc", "Stacktrace", "backtrace", "bad_alloc", "internal error",
         "MPI_ABORT", "terminate called")


def run_limited(strata, sets, limit_bytes, extra=()):
    """Run under an address-space limit (prlimit --as); the process and the
    seconds it took."""
    t0 = time.time()
    p = strata.run(sets, args=extra, check=False,
                   prefix=["prlimit", "--as=%d" % limit_bytes] if limit_bytes else [])
    return p, time.time() - t0


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--limit-gb", type=float, default=3)
    ap.add_argument("--max-seconds", type=float, default=5)
    ap.add_argument("--factor", type=float, default=1.5)
    ap.add_argument("--oom-set", action="append", default=[],
                    help="with --no-memory-check under --oom-limit-gb these settings run out "
                         "of memory in an allocation: exit status 3 with 'out of memory'")
    ap.add_argument("--oom-limit-gb", type=float, default=0.6)
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    limit = int(a.limit_gb * 2**30)
    c = checks.Checks()
    with folders.work() as tmp:
        cases = [
            ("Global refinement = 12 under %g GB" % a.limit_gb,
             ["Geometry/Global refinement=12"], limit,
             ["Geometry/Global refinement", "too large", "per rank are available",
              "RLIMIT_AS"]),
            ("Cells per direction = 100000, 100000",
             # Under the limit too: without the check such a run takes
             # every byte of the machine (measured: killed after 267 s).
             ["Geometry/Cells per direction=100000, 100000"], limit,
             ["Geometry/Cells per direction", "too large", "per rank are available"]),
        ]
        for name, sets, lim, expected in cases:
            out = os.path.join(tmp, "refused")
            p, elapsed = run_limited(strata, sets + ["Output directory=" + out], lim)
            problems = checks.stop_problems(p, 2, expected, NOISE)
            if elapsed > a.max_seconds:
                problems.append("took %.1f s, more than %g s" % (elapsed, a.max_seconds))
            print("%s %s: exit %d in %.1f s: %s" % ("ok  " if not problems else "FAIL", name,
                  p.returncode, elapsed, (p.stderr.strip().splitlines() or [""])[-1][:400]))
            c.extend("%s: %s" % (name, x) for x in problems)

        if a.oom_set:
            # Past the check (--no-memory-check): an allocation fails.
            out = os.path.join(tmp, "oom")
            p, elapsed = run_limited(strata, a.oom_set + ["Output directory=" + out],
                                     int(a.oom_limit_gb * 2**30), ["--no-memory-check"])
            text = p.stdout + p.stderr
            problems = []
            if p.returncode != 3:
                problems.append("exit status %d, expected 3" % p.returncode)
            if text.count("the run stopped: out of memory") != 1:
                problems.append("no single 'the run stopped: out of memory'")
            for noise in NOISE:
                if noise in text:
                    problems.append("output has %r" % noise)
            print("%s out of memory past the check: exit %d in %.1f s: %s" % (
                "ok  " if not problems else "FAIL", p.returncode, elapsed,
                (p.stderr.strip().splitlines() or [""])[-1][:200]))
            c.extend("out of memory: " + x for x in problems)

        # The scene as given fits, under the same limit, and says so.
        out = os.path.join(tmp, "fits")
        p, elapsed = run_limited(strata, ["Output directory=" + out], limit)
        problems = []
        m = re.search(r"estimated memory ([0-9.e+]+) GB of ([0-9.e+]+) GB available", p.stdout)
        if p.returncode != 0:
            problems.append("exit status %d:\n%s" % (p.returncode, (p.stdout + p.stderr)[-2000:]))
        elif not m:
            problems.append("no 'estimated memory X GB of Y GB available' on the start-up line")
        else:
            estimate = float(m.group(1)) * 1e3
            available = float(m.group(2)) * 1e3
            peak = max(r["peak_memory_MB"] for r in statistics.read(out)) * 1.048576
            ratio = estimate / peak
            print("     estimated %.0f MB per rank, measured peak %.0f MB (ratio %.2f), "
                  "%.0f MB available" % (estimate, peak, ratio, available))
            if not (1 / a.factor <= ratio <= a.factor):
                problems.append("estimate %.0f MB is not within a factor %g of the peak %.0f MB"
                                % (estimate, a.factor, peak))
            if available > limit / 1e6 * 1.001:
                problems.append("available %.0f MB is more than the limit %.0f MB"
                                % (available, limit / 1e6))
        print("%s the scene under %g GB: exit %d in %.1f s" % (
            "ok  " if not problems else "FAIL", a.limit_gb, p.returncode, elapsed))
        c.extend("fits: " + x for x in problems)
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

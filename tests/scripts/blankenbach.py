#!/usr/bin/env python3
"""Blankenbach et al. (1989) steady convection: run a prm to its end time
and compare Nu, Vrms, q1, q2 of the last step with the published values
(Blankenbach et al. 1989, Geophys. J. Int. 98).

  blankenbach.py --strata build/strata --prm prm/blankenbach-1a.prm
      --case 1a [--np 2] [--set ...] [--tolerance nusselt=0.01 vrms=0.01 ...]
      [--steady 1e-5] [--compare-np 1]

--tolerance bounds the relative error of each listed quantity; --steady
bounds the relative change of Nu and Vrms over the last 10% of the run (so
that a run that has not reached steady state fails); --compare-np runs the
same prm on that many ranks too and asserts that the values agree to 1e-6.
"""

import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import analytic, checks, options, run  # noqa: E402

REFERENCE = analytic.BLANKENBACH


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--case", choices=sorted(REFERENCE), required=True)
    ap.add_argument("--tolerance", nargs="+", default=[], help="quantity=relative error")
    ap.add_argument("--steady", type=float, default=1e-5)
    ap.add_argument("--compare-np", type=int)
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    ref = REFERENCE[a.case]
    c = checks.Checks()
    with tempfile.TemporaryDirectory() as tmp:
        rows = strata.statistics(os.path.join(tmp, "a"))
        last = rows[-1]
        for k, v in ref.items():
            print("%-8s %.6f  (Blankenbach %s: %.6f, relative error %.2e)"
                  % (k, last[k], a.case, v, abs(last[k] / v - 1)))
        for item in a.tolerance:
            k, tol = item.split("=")
            e = abs(last[k] / ref[k] - 1)
            if e > float(tol):
                c.fail("%s off by %.2e (tolerance %s)" % (k, e, tol))
        tail = [r for r in rows if r["time"] >= 0.9 * last["time"]]
        for k in ("nusselt", "vrms"):
            change = abs(tail[-1][k] - tail[0][k]) / abs(tail[-1][k])
            print("%s changed by %.2e over the last 10%% of the run" % (k, change))
            if change > a.steady:
                c.fail("%s not steady: changed by %.2e (tolerance %g)" % (k, change, a.steady))
        print("steps %d, wall %.1f s" % (last["step"], last["wall_seconds"]))
        if a.compare_np:
            other = strata.statistics(os.path.join(tmp, "b"), np=a.compare_np)[-1]
            for k in ref:
                d = abs(other[k] / last[k] - 1)
                print("%s on %d vs %d ranks: relative difference %.2e" % (k, a.compare_np, a.np, d))
                if d > 1e-6:
                    c.fail("%s differs between %d and %d ranks by %.2e" % (k, a.np, a.compare_np, d))
    return c.finish(count=False)


if __name__ == "__main__":
    sys.exit(main())

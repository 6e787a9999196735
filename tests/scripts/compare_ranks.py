#!/usr/bin/env python3
"""Run a prm on 1 and on N ranks and compare statistics.csv step by step:
some columns exactly, some within an absolute bound (--within, for a
census whose decisions can flip on round-off), the others to a relative
tolerance."""

import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run  # noqa: E402


def main():
    ap = options.parser(__doc__, np=2)
    ap.add_argument("--exact", nargs="*", default=[], help="columns that must agree exactly")
    ap.add_argument("--within", nargs="*", default=[], metavar="COLUMN=LIMIT",
                    help="columns whose difference may be at most LIMIT (absolute)")
    ap.add_argument("--close", nargs="*", default=[], help="columns compared with --tolerance")
    ap.add_argument("--tolerance", type=float, default=1e-6)
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    c = checks.Checks()
    with tempfile.TemporaryDirectory() as tmp:
        rows = {np: strata.statistics(os.path.join(tmp, "np%d" % np), np=np, fields=False)
                for np in (1, a.np)}
    one, many = rows[1], rows[a.np]
    if len(one) != len(many):
        print("FAIL %d steps on 1 rank, %d on %d ranks" % (len(one), len(many), a.np))
        return 1
    within = {}
    for item in a.within:
        column, _, limit = item.partition("=")
        within[column] = float(limit)
    for column in a.exact + list(within) + a.close:
        worst = 0.0
        for r1, rn in zip(one, many):
            if column in a.exact or column in within:
                worst = max(worst, abs(r1[column] - rn[column]))
            else:
                worst = max(worst, abs(r1[column] - rn[column]) / max(abs(r1[column]), 1e-300))
        limit = 0 if column in a.exact else within.get(column, a.tolerance)
        c.check(worst <= limit, "%-26s largest difference over %d steps %.3e (limit %.0e)"
                % (column, len(one), worst, limit))
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

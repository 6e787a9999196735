#!/usr/bin/env python3
"""Run two scenes and compare the last row of their statistics.csv: each
--close column to a relative --tolerance. The scenes: --prm with
--scene-set, and --reference-prm (default: the same prm) with
--reference-set; --set applies to both. E.g. a benchmark written as an
ordinary scene against the built-in one, or a law written as an expression
against the built-in law."""

import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run  # noqa: E402


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--reference-prm", help="the prm the scene is compared with")
    ap.add_argument("--scene-set", action="append", default=[], help="for the scene only")
    ap.add_argument("--reference-set", action="append", default=[],
                    help="for the reference only")
    ap.add_argument("--close", nargs="+", required=True, help="columns compared")
    ap.add_argument("--tolerance", type=float, required=True, help="relative")
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    reference = run.Strata.from_args(a, prm=a.reference_prm or a.prm)  # with the same --set
    c = checks.Checks()
    with tempfile.TemporaryDirectory() as tmp:
        mine = strata.statistics(os.path.join(tmp, "scene"), sets=a.scene_set, fields=False)[-1]
        theirs = reference.statistics(os.path.join(tmp, "reference"), sets=a.reference_set,
                                      fields=False)[-1]
    for column in a.close:
        x, y = mine[column], theirs[column]
        difference = abs(x - y) / max(abs(y), 1e-300)
        c.check(difference <= a.tolerance, "%-10s %.12g against %.12g: relative difference %.2e "
                "(limit %.0e)" % (column, x, y, difference, a.tolerance))
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Run a prm with 'Stokes solver/Reuse unchanged matrix' true and false and
compare statistics.csv step by step: the kept matrix (right-hand side
assembled alone, the AMG of the step before) must give the solution of a
full assembly to a relative tolerance, and the run that may keep it must
have kept it on at least the given number of steps (so the comparison is
not between two full assemblies)."""

import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run  # noqa: E402

REUSE = "Stokes solver/Reuse unchanged matrix="


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--close", nargs="+", required=True, help="columns compared")
    ap.add_argument("--tolerance", type=float, default=1e-10)
    ap.add_argument("--min-reused", type=int, required=True,
                    help="steps on which the reusing run must have kept the matrix")
    ap.add_argument("--max-reused", type=int, default=None,
                    help="at most this many (a scene whose matrix changes: 0)")
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    c = checks.Checks()
    with tempfile.TemporaryDirectory() as tmp:
        kept = strata.statistics(os.path.join(tmp, "kept"), [REUSE + "true"], fields=False)
        full = strata.statistics(os.path.join(tmp, "full"), [REUSE + "false"], fields=False)
    n_kept = sum(int(r["matrix_reused"]) for r in kept)
    c.check(n_kept >= a.min_reused, "matrix kept on %d of %d steps (at least %d)"
            % (n_kept, len(kept), a.min_reused))
    if a.max_reused is not None:
        c.check(n_kept <= a.max_reused, "matrix kept on %d steps (at most %d)"
                % (n_kept, a.max_reused))
    c.check(sum(int(r["matrix_reused"]) for r in full) == 0,
            "never kept with 'Reuse unchanged matrix = false'")
    if len(kept) != len(full):
        print("FAIL %d steps keeping the matrix, %d assembling it" % (len(kept), len(full)))
        return 1
    for column in a.close:
        worst = max(abs(k[column] - f[column]) / max(abs(f[column]), 1e-300)
                    for k, f in zip(kept, full))
        c.check(worst <= a.tolerance, "%-12s largest relative difference over %d steps %.3e "
                "(limit %.0e)" % (column, len(kept), worst, a.tolerance))
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

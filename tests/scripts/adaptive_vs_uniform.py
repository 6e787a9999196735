#!/usr/bin/env python3
"""Run a scene on a uniform mesh and on an adaptive one and compare the last
row of statistics.csv: each --column of the adaptive run within --tolerance
(relative) of the uniform run's, with at most --max-cell-fraction of its
cells. The two runs share the --set arguments; --uniform and --adaptive add
their own."""

import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run  # noqa: E402


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--uniform", nargs="+", default=[], help="parameters of the uniform run")
    ap.add_argument("--adaptive", nargs="+", default=[], help="parameters of the adaptive run")
    ap.add_argument("--column", nargs="+", required=True)
    ap.add_argument("--tolerance", type=float, required=True)
    ap.add_argument("--max-cell-fraction", type=float, required=True)
    ap.add_argument("--uniform-cells", type=int, required=True,
                    help="the uniform mesh's cells (its statistics have no cell column)")
    a = ap.parse_args()
    c = checks.Checks()
    strata = run.Strata.from_args(a)
    with tempfile.TemporaryDirectory() as tmp:
        uniform = strata.statistics(os.path.join(tmp, "uniform"), a.uniform, fields=False)[-1]
        adaptive = strata.statistics(os.path.join(tmp, "adaptive"), a.adaptive, fields=False)[-1]
    for column in a.column:
        d = abs(adaptive[column] - uniform[column]) / abs(uniform[column])
        c.check(d <= a.tolerance, "%s: adaptive %.6e, uniform %.6e (relative difference %.2e, at most %g)"
                % (column, adaptive[column], uniform[column], d, a.tolerance))
    cells = adaptive["cells"]
    n_uniform = a.uniform_cells
    c.check(cells <= a.max_cell_fraction * n_uniform,
            "adaptive mesh: %d cells, %.1f%% of the uniform mesh's %d (at most %.0f%%)"
            % (cells, 100 * cells / n_uniform, n_uniform, 100 * a.max_cell_fraction))
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

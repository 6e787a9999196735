#!/usr/bin/env python3
"""Convergence study: run a prm at successive global refinements, compute the
rates of the error norms in statistics.csv, and compare rates and values with
expectations. Exit status 0 only if every check passes.

  convergence.py --strata BIN --prm FILE --refinements 4 5 6 7
                 --rate u_L2=3 --rate p_L2=2 [--min-rate p_L2=2]
                 [--rate-tolerance 0.15] [--reference FILE.csv]
                 [--reference-tolerance 1e-3] [--np 2] [--set A/B=v ...]
"""

import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run  # noqa: E402

NORMS = ["u_L1", "u_L2", "p_L1", "p_L2"]


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--refinements", type=int, nargs="+", required=True)
    ap.add_argument("--rate", action="append", default=[],
                    help="NAME=R: every successive rate within tolerance of R")
    ap.add_argument("--min-rate", action="append", default=[],
                    help="NAME=R: the last rate at least R (1 - tolerance)")
    ap.add_argument("--fit-rate", action="append", default=[],
                    help="NAME=R: the least-squares slope over all refinements at least R (1 - tolerance)")
    ap.add_argument("--rate-tolerance", type=float, default=0.15)
    ap.add_argument("--reference", help="CSV: refinement and norm columns")
    ap.add_argument("--reference-tolerance", type=float, default=1e-3)
    ap.add_argument("--workdir", default="convergence-output")
    ap.add_argument("--write-reference",
                    help="write the computed norms to this CSV (to create a reference)")
    a = ap.parse_args()

    strata = run.Strata.from_args(a)
    errors = {}
    for r in a.refinements:
        row = strata.statistics(os.path.join(a.workdir, "refinement-%d" % r),
                                ["Geometry/Global refinement=%d" % r], fields=False)[-1]
        errors[r] = {n: row[n] for n in NORMS}

    c = checks.Checks()
    check = c.check
    print("%-10s" % "refinement" + "".join("%14s %6s" % (n, "rate") for n in NORMS))
    rates = {n: [] for n in NORMS}
    for i, r in enumerate(a.refinements):
        line = "%-10d" % r
        for n in NORMS:
            rate = ""
            if i > 0:
                prev = a.refinements[i - 1]
                factor = 2 ** (r - prev)
                value = math.log(errors[prev][n] / errors[r][n]) / math.log(factor)
                rates[n].append(value)
                rate = "%.3f" % value
            line += "%14.6e %6s" % (errors[r][n], rate)
        print(line)

    for spec in a.rate:
        name, expected = spec.split("=")
        expected = float(expected)
        for value in rates[name]:
            check(abs(value - expected) <= a.rate_tolerance * expected,
                  "%s rate %.3f within %.0f%% of %g" % (name, value, 100 * a.rate_tolerance, expected))
    for spec in a.min_rate:
        name, expected = spec.split("=")
        expected = float(expected)
        value = rates[name][-1]
        check(value >= (1 - a.rate_tolerance) * expected,
              "%s last rate %.3f at least %g (%.0f%% tolerance)" % (name, value, expected, 100 * a.rate_tolerance))

    for spec in a.fit_rate:
        name, expected = spec.split("=")
        expected = float(expected)
        xs = [r * math.log(2) for r in a.refinements]
        ys = [-math.log(errors[r][name]) for r in a.refinements]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        slope = (sum((x - mx) * (y - my) for x, y in zip(xs, ys))
                 / sum((x - mx) ** 2 for x in xs))
        check(slope >= (1 - a.rate_tolerance) * expected,
              "%s fitted rate %.3f at least %g (%.0f%% tolerance)"
              % (name, slope, expected, 100 * a.rate_tolerance))

    if a.write_reference:
        with open(a.write_reference, "w") as f:
            f.write("refinement," + ",".join(NORMS) + ",source\n")
            for r in a.refinements:
                f.write("%d," % r + ",".join("%.6e" % errors[r][n] for n in NORMS)
                        + ",strata %s %s\n" % (os.path.basename(a.prm), " ".join(a.set)))
    if a.reference:
        with open(a.reference) as f:
            reference = {int(row["refinement"]): row for row in csv.DictReader(f)}
        for r in a.refinements:
            if r not in reference:
                continue
            for n in NORMS:
                if reference[r].get(n) in (None, ""):
                    continue
                ref = float(reference[r][n])
                rel = abs(errors[r][n] - ref) / ref
                check(rel <= a.reference_tolerance,
                      "refinement %d %s = %.6e, reference %.6e (relative difference %.1e, tolerance %.0e)"
                      % (r, n, errors[r][n], ref, rel, a.reference_tolerance))
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

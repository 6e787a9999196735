#!/usr/bin/env python3
"""Convergence study: run a prm at successive global refinements, compute the
rates of the error norms in statistics.csv, and compare rates and values with
expectations. Exit status 0 only if every check passes.

  convergence.py --strata BIN --prm FILE --refinements 4 5 6 7
                 --rate u_L2=3 --rate p_L2=2 [--min-rate p_L2=2]
                 [--rate-tolerance 0.15] [--reference FILE.csv]
                 [--reference-tolerance 1e-3] [--np 2] [--set A/B=v ...]
                 [--max-error u_L2=1e-4@6] [--max-ratio u_L2/u_L2_interpolant=2]

--max-ratio compares an FE error with the error of the exact solution's own
interpolant (velocity) or cellwise L2 projection (pressure) in the same
space, which Strata computes from the analytic formula, not from the solve
(columns u_L2_interpolant and p_L2_projection of a benchmark): an
independent reference, unlike a file of Strata's earlier output.
"""

import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run  # noqa: E402

NORMS = ["u_L1", "u_L2", "p_L1", "p_L2"]
BEST = ["u_L2_interpolant", "p_L2_projection"]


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
    ap.add_argument("--max-error", action="append", default=[],
                    help="NAME=VALUE@REFINEMENT: the error at that refinement at most VALUE")
    ap.add_argument("--max-ratio", action="append", default=[],
                    help="NAME/BEST=F: NAME at most F times BEST at every refinement "
                         "(BEST: u_L2_interpolant or p_L2_projection)")
    ap.add_argument("--min-ratio", action="append", default=[],
                    help="NAME/BEST=F: NAME at least F times BEST at every refinement")
    ap.add_argument("--workdir", default="convergence-output")
    ap.add_argument("--write-reference",
                    help="write the computed norms to this CSV (to create a reference)")
    a = ap.parse_args()

    strata = run.Strata.from_args(a)
    errors = {}
    for r in a.refinements:
        row = strata.statistics(os.path.join(a.workdir, "refinement-%d" % r),
                                ["Geometry/Global refinement=%d" % r], fields=False)[-1]
        errors[r] = {n: row[n] for n in NORMS + BEST if n in row}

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

    if all(b in errors[r] for b in BEST for r in a.refinements):
        print("%-10s" % "" + "".join("%17s %6s" % (n, "rate") for n in BEST)
              + "  u_L2/interpolant p_L2/projection")
        for i, r in enumerate(a.refinements):
            line = "%-10d" % r
            for n in BEST:
                rate = ""
                if i > 0:
                    prev = a.refinements[i - 1]
                    rate = "%.3f" % (math.log(errors[prev][n] / errors[r][n]) / math.log(2 ** (r - prev)))
                line += "%17.6e %6s" % (errors[r][n], rate)
            line += "  %16.3f %15.3f" % (errors[r]["u_L2"] / errors[r]["u_L2_interpolant"],
                                          errors[r]["p_L2"] / errors[r]["p_L2_projection"])
            print(line)

    for spec in a.max_error:
        name, rest = spec.split("=")
        bound, r = rest.split("@")
        bound, r = float(bound), int(r)
        check(errors[r][name] <= bound,
              "refinement %d %s = %.4e at most %.3g" % (r, name, errors[r][name], bound))
    for spec, sense in [(s_, "max") for s_ in a.max_ratio] + [(s_, "min") for s_ in a.min_ratio]:
        names, factor = spec.split("=")
        name, best = names.split("/")
        factor = float(factor)
        for r in a.refinements:
            ratio = errors[r][name] / errors[r][best]
            ok = ratio <= factor if sense == "max" else ratio >= factor
            check(ok, "refinement %d %s / %s = %.3f %s %g"
                  % (r, name, best, ratio, "at most" if sense == "max" else "at least", factor))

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

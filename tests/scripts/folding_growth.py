#!/usr/bin/env python3
"""Instantaneous folding growth rates from Strata against the thick-plate
solution (doc/folding.md).

  folding_growth.py --strata BUILD/strata --prm prm/folding-growth.prm
                    --ratio 100 [--multiples 0.7 0.85 1 1.2 1.4]
                    [--tolerance 0.05] [--np 1] [--output DIR] [--csv FILE]

For the viscosity ratio R it runs prm/folding-growth.prm at wavelengths
lambda = m * lambda_d (lambda_d: the thick-plate dominant wavelength for
walls at lambda/2 from the layer, as in the prm's box) for each multiple m,
one solve each. The growth rate q is the cos(k x) coefficient of the
vertical velocity along the two interfaces (from tracers, trapezoidal rule
over the half wavelength), divided by the amplitude A and the shortening
rate 1/L. Checks:
  - q within --tolerance of the thick-plate q of the same box, every run;
  - with three multiples or more, the wavelength of maximal q, from a
    least-squares parabola through (ln lambda, q) (less the same
    parabola's bias on the theory's values), within --tolerance of the
    theory's lambda_d.
Prints a table (and writes it to --csv); exit status 1 if a check fails."""

import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import folding_theory, options, run, statistics  # noqa: E402

AMPLITUDE = 0.05   # of the layer's centre line, in layer thicknesses
N_SAMPLES = 32     # tracer intervals along each interface


def box(lam):
    """Half a wavelength wide, walls lambda/2 from the layer of unit
    thickness; coarse cells of about 2 (the prm's refinement regions
    refine towards the interfaces)."""
    length, height = lam / 2, lam + 1
    return length, height, max(1, round(length / 2)), max(1, round(height / 2))


def run_one(strata, output, lam, ratio):
    length, height, nx, ny = box(lam)
    yc = height / 2
    names, points = [], []
    for side, y in (("top", yc + 0.5), ("bottom", yc - 0.5)):
        for j in range(N_SAMPLES + 1):
            names.append("%s%d" % (side, j))
            points.append("%.12g, %.12g" % (j * length / N_SAMPLES, y))
    out = os.path.join(output, "R%g-lambda%.4g" % (ratio, lam))
    sets = ["Geometry/Box extent=%.12g, %.12g" % (length, height),
            "Geometry/Cells per direction=%d, %d" % (nx, ny),
            "Materials/Constants=lambda = %.12g, A = %g, yc = %.12g" % (lam, AMPLITUDE, yc),
            "Materials/Viscosity=matrix: 1, layer: %g" % ratio,
            "Boundary conditions/Top velocity=%.12g" % (height / length),
            "Postprocess/Tracer names=" + ", ".join(names),
            "Postprocess/Tracer points=" + "; ".join(points)]
    stats = strata.statistics(out, sets)[0]
    row = statistics.read(out, "tracers.csv")[0]
    k, rate = 2 * math.pi / lam, 1 / length
    q = []
    for side in ("top", "bottom"):
        s = 0.0
        for j in range(N_SAMPLES + 1):
            w = 0.5 if j in (0, N_SAMPLES) else 1.0
            s += w * row["%s%d_velocity_y" % (side, j)] * math.cos(k * j * length / N_SAMPLES)
        q.append(2.0 / N_SAMPLES * s / (AMPLITUDE * rate))
    return 0.5 * (q[0] + q[1]), abs(q[0] - q[1]), stats


def parabola_vertex(x, y):
    """Vertex of the least-squares parabola y = a + b x + c x^2."""
    n = len(x)
    sums = [sum(xi ** p for xi in x) for p in range(5)]
    rhs = [sum(yi * xi ** p for xi, yi in zip(x, y)) for p in range(3)]
    m = [[sums[i + j] for j in range(3)] for i in range(3)]
    a, b, c = folding_theory.solve_linear(m, rhs)
    if n < 3 or c >= 0:
        raise ValueError("the growth rates have no maximum in the sampled range")
    return -b / (2 * c)


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--ratio", type=float, required=True)
    ap.add_argument("--multiples", type=float, nargs="+", default=[0.75, 0.87, 1, 1.15, 1.33])
    ap.add_argument("--tolerance", type=float, default=0.05)
    ap.add_argument("--output", default="output/folding-growth")
    ap.add_argument("--csv")
    a = ap.parse_args()

    R = a.ratio
    lam_d = folding_theory.dominant_wavelength(R, folding_theory.HALF_WAVELENGTH)
    lam_inf = folding_theory.dominant_wavelength(R)
    lam_thin = folding_theory.dominant_wavelength(R, theory="thin")
    print("R = %g: dominant wavelength / h: thick plate %.3f (walls at lambda/2), "
          "%.3f (infinite matrix), thin plate %.3f" % (R, lam_d, lam_inf, lam_thin))
    print("%9s %10s %10s %10s %8s %10s %8s %7s" % ("lambda/h", "q Strata", "q thick",
          "q thin", "error", "top-bot", "outer", "dofs"))
    failed, rows = False, []
    for m in a.multiples:
        lam = m * lam_d
        q, spread, stats = run_one(run.Strata.from_args(a), a.output, lam, R)
        q_thick = folding_theory.thick_plate_growth_rate(2 * math.pi / lam, R, lam / 2)
        q_thin = folding_theory.thin_plate_growth_rate(2 * math.pi / lam, R)
        error = q / q_thick - 1
        bad = not (abs(error) <= a.tolerance)
        failed |= bad
        rows.append({"R": R, "lambda_over_h": lam, "q_strata": q, "q_thick": q_thick,
                     "q_thick_infinite": folding_theory.thick_plate_growth_rate(
                         2 * math.pi / lam, R),
                     "q_thin": q_thin, "relative_error": error,
                     "outer_iterations": stats.get("outer_iterations"),
                     "dofs": stats.get("dofs"), "particles": stats.get("particles"),
                     "cells": stats.get("cells"),
                     "wall_seconds": stats.get("wall_seconds")})
        print("%9.3f %10.4f %10.4f %10.4f %+7.2f%% %10.2e %8s %7s%s" % (
            lam, q, q_thick, q_thin, 100 * error, spread,
            stats.get("outer_iterations"), stats.get("dofs"), "  FAIL" if bad else ""),
            flush=True)
    if len(rows) >= 3:
        x = [math.log(r["lambda_over_h"]) for r in rows]
        # The parabola is not the curve: its vertex through the theory's own
        # values at the same wavelengths is off lambda_d by a bias that is
        # taken out of Strata's vertex.
        lam_fit = math.exp(parabola_vertex(x, [r["q_strata"] for r in rows]))
        lam_fit_theory = math.exp(parabola_vertex(x, [r["q_thick"] for r in rows]))
        lam_max = lam_fit * lam_d / lam_fit_theory
        error = lam_max / lam_d - 1
        bad = not (abs(error) <= a.tolerance)
        failed |= bad
        print("wavelength of maximal growth / h: Strata %.3f, theory %.3f: %+.2f%% (parabola "
              "vertices through Strata's and the theory's values: %.3f and %.3f)%s"
              % (lam_max, lam_d, 100 * error, lam_fit, lam_fit_theory, "  FAIL" if bad else ""))
    if a.csv:
        statistics.write_csv(a.csv, rows)
    if failed:
        print("FAILED: tolerance %g" % a.tolerance)
        return 1
    print("OK (tolerance %g)" % a.tolerance)
    return 0


if __name__ == "__main__":
    sys.exit(main())

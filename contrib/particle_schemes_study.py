#!/usr/bin/env python3
"""Accuracy of the particle weight schemes, for both elements:
SolKz (smooth coefficients: only the particle quadrature limits the rates)
at four refinements with 16 random particles per cell, and the hydrostatic
layer (prm/hydrostatic.prm, interface on a cell face: any velocity is
spurious). Writes particle-schemes.csv and particle-schemes-table.md.

  /usr/bin/python3 contrib/particle_schemes_study.py [--out doc/benchmarks]
"""

import math
import os
import sys
import tempfile

from strata_tools import ROOT, options, run, statistics

ELEMENTS = {"Q1-P0": [4, 5, 6, 7], "Q2-P1disc": [3, 4, 5, 6]}
SCHEMES = ["none", "gauss", "fixed", "constant", "linear", "quadratic", "bilinear", "bicubic",
           "reduced-bicubic"]


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA, prm=None)
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    ap.add_argument("--ppc", type=int, default=16)
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    kz = os.path.join(ROOT, "prm", "benchmarks", "solkz.prm")
    hydro = os.path.join(ROOT, "prm", "hydrostatic.prm")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for element, refinements in ELEMENTS.items():
            for scheme in SCHEMES:
                particles = (["Particles/Particles per cell=0"] if scheme == "none" else
                             ["Particles/Particles per cell=%d" % a.ppc,
                              "Particles/Initial layout=random", "Particles/Weights=" + scheme])
                base = particles + ["Discretization/Stokes element=" + element]
                errors = [strata.statistics(tmp, base + ["Geometry/Global refinement=%d" % r],
                                            prm=kz, fields=False)[-1] for r in refinements]
                vrms = strata.statistics(tmp, base + ["Materials/Layout=dense: y < 0.5"], prm=hydro,
                                         fields=False)[-1]["vrms"]
                rate = lambda key: math.log2(errors[-2][key] / errors[-1][key])  # noqa: E731
                row = {"element": element, "weights": scheme,
                       "u_L2": errors[-1]["u_L2"], "u_rate": rate("u_L2"),
                       "p_L2": errors[-1]["p_L2"], "p_rate": rate("p_L2"),
                       "particles_per_cell": (errors[-1].get("particles_mean_per_cell") or 0),
                       "hydrostatic_vrms": vrms}
                rows.append(row)
                print(row, flush=True)
    os.makedirs(a.out, exist_ok=True)
    statistics.write_csv(os.path.join(a.out, "particle-schemes.csv"), rows)
    statistics.write_markdown(
        os.path.join(a.out, "particle-schemes-table.md"),
        ["element", "weights", "SolKz u_L2 (finest)", "u rate", "p_L2 (finest)", "p rate",
         "particles per cell", "hydrostatic vrms"],
        [[r["element"], "Gauss points, no particles" if r["weights"] == "none" else r["weights"],
          "%.3e" % r["u_L2"], "%.2f" % r["u_rate"], "%.3e" % r["p_L2"], "%.2f" % r["p_rate"],
          "%.1f" % r["particles_per_cell"], "%.1e" % r["hydrostatic_vrms"]] for r in rows])
    print("wrote", os.path.join(a.out, "particle-schemes-table.md"))


if __name__ == "__main__":
    sys.exit(main())

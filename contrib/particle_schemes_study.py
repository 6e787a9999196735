#!/usr/bin/env python3
"""Accuracy of the particle weight schemes, for both elements:
SolKz (smooth coefficients: only the particle quadrature limits the rates)
at four refinements with 16 random particles per cell, and the hydrostatic
layer (prm/hydrostatic.prm, interface on a cell face: any velocity is
spurious). Writes particle-schemes.csv and particle-schemes-table.md.

  /usr/bin/python3 contrib/particle_schemes_study.py [--out doc/benchmarks]
"""

import argparse
import csv
import math
import os
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "scripts"))
import strata_run  # noqa: E402

ELEMENTS = {"Q1-P0": [4, 5, 6, 7], "Q2-P1disc": [3, 4, 5, 6]}
SCHEMES = ["none", "gauss", "fixed", "constant", "linear", "quadratic", "bilinear", "bicubic"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--strata", default=os.path.join(ROOT, "build", "strata"))
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    ap.add_argument("--ppc", type=int, default=16)
    a = ap.parse_args()
    kz = os.path.join(ROOT, "prm", "benchmarks", "solkz.prm")
    hydro = os.path.join(ROOT, "prm", "hydrostatic.prm")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for element, refinements in ELEMENTS.items():
            for scheme in SCHEMES:
                particles = (["Particles/Particles per cell=0"] if scheme == "none" else
                             ["Particles/Particles per cell=%d" % a.ppc,
                              "Particles/Initial layout=random", "Particles/Weights=" + scheme])
                base = particles + ["Discretization/Stokes element=" + element,
                                    "Output/Write fields=false", "Output directory=" + tmp]
                errors = []
                for r in refinements:
                    strata_run.run(a.strata, kz, sets=base + ["Geometry/Global refinement=%d" % r])
                    errors.append(strata_run.read_statistics(tmp)[-1])
                strata_run.run(a.strata, hydro, sets=base + ["Materials/Layout=dense: y < 0.5"])
                vrms = strata_run.read_statistics(tmp)[-1]["vrms"]
                rate = lambda key: math.log2(errors[-2][key] / errors[-1][key])  # noqa: E731
                row = {"element": element, "weights": scheme,
                       "u_L2": errors[-1]["u_L2"], "u_rate": rate("u_L2"),
                       "p_L2": errors[-1]["p_L2"], "p_rate": rate("p_L2"),
                       "particles_per_cell": (errors[-1].get("particles_mean_per_cell") or 0),
                       "hydrostatic_vrms": vrms}
                rows.append(row)
                print(row, flush=True)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "particle-schemes.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(a.out, "particle-schemes-table.md"), "w") as f:
        f.write("| element | weights | SolKz u_L2 (finest) | u rate | p_L2 (finest) | p rate "
                "| particles per cell | hydrostatic vrms |\n" + "|---" * 8 + "|\n")
        for r in rows:
            f.write("| %s | %s | %.3e | %.2f | %.3e | %.2f | %.1f | %.1e |\n"
                    % (r["element"], "Gauss points, no particles" if r["weights"] == "none" else r["weights"],
                       r["u_L2"], r["u_rate"], r["p_L2"], r["p_rate"], r["particles_per_cell"],
                       r["hydrostatic_vrms"]))
    print("wrote", os.path.join(a.out, "particle-schemes-table.md"))


if __name__ == "__main__":
    sys.exit(main())

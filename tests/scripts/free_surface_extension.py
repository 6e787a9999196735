#!/usr/bin/env python3
"""A box stretched under a free surface (prm/benchmarks/free-surface-extension.prm):
the side face moves out at V, the uniform fluid stretches in pure shear
u = (V x / L, -V y / L) and its flat surface sinks, h(t) = h0 L0 / L(t).

Checked against the scheme, which holds all of it exactly in space (Q2
velocity, the mesh moving affinely): every step the box length
L_n = L0 + V t_n, the surface h_{n+1} = h_n (1 - dt V / L_n) (the explicit
update, flat: surface_min = surface_max), vrms of the pure shear
V sqrt((L^2 + h^2) / 3) / L, and, with the prm's fixed temperatures 0 and 1
at bottom and surface, T = y / h at the tracers and the heat flux out of
the surface, -kappa L / h (per unit width in 3D, the box 1 deep); all to
--tolerance (relative). In 3D (--set Dimension=3) z is up. The continuous
h0 L0 / L(t) is printed beside, the scheme's first-order distance from it.
No particle is lost."""

import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run, statistics  # noqa: E402


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--velocity", type=float, default=0.5, help="V of the prm")
    ap.add_argument("--length", type=float, default=2.0, help="L0 of the prm")
    ap.add_argument("--height", type=float, default=1.0, help="h0 of the prm")
    ap.add_argument("--diffusivity", type=float, default=0.01, help="kappa of the prm")
    ap.add_argument("--tolerance", type=float, default=1e-9)
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    c = checks.Checks()
    V = a.velocity
    with tempfile.TemporaryDirectory() as tmp:
        rows = strata.statistics(tmp, fields=False)
        tracers = statistics.read(tmp, "tracers.csv")
    h, worst = a.height, {"box": 0.0, "surface": 0.0, "flat": 0.0, "vrms": 0.0, "T": 0.0,
                          "flux": 0.0}
    vertical = "z" if "box_upper_z" in rows[0] else "y"
    previous = None
    for r, tr in zip(rows, tracers):
        t = r["time"]
        if previous is not None:
            dt = t - previous["time"]
            h *= 1 - dt * V / (a.length + V * previous["time"])
        L = a.length + V * t
        worst["box"] = max(worst["box"], abs(r["box_upper_x"] - L) / L)
        worst["surface"] = max(worst["surface"], abs(r["surface_max"] - h) / h)
        worst["flat"] = max(worst["flat"], (r["surface_max"] - r["surface_min"]) / h)
        # The flow of the surface as it is (the row's h), not the scheme's.
        hr = r["surface_max"]
        vrms = V * math.sqrt((L * L + hr * hr) / 3) / L
        worst["vrms"] = max(worst["vrms"], abs(r["vrms"] - vrms) / vrms)
        for n in [k[:-len("_temperature")] for k in tr if k.endswith("_temperature")]:
            worst["T"] = max(worst["T"], abs(tr[n + "_temperature"] - tr[n + "_" + vertical] / hr))
        flux = -a.diffusivity * L / hr
        worst["flux"] = max(worst["flux"], abs(r["heat_flux_top"] - flux) / abs(flux))
        previous = r
    last = rows[-1]
    exact = a.height * a.length / (a.length + V * last["time"])
    print("t = %g: surface %.12f, the scheme's %.12f, the continuous h0 L0 / L %.12f (%.2e)"
          % (last["time"], last["surface_max"], h, exact, (h - exact) / exact))
    for what, value in worst.items():
        c.check(value <= a.tolerance, "%-7s largest relative error %.2e" % (what, value))
    c.check(len(rows) > 10, "%d steps" % (len(rows) - 1))
    lost = sum(r.get("particles_lost", 0) for r in rows)
    c.check(lost == 0, "%d particles lost" % lost)
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The linear relaxation solution (contrib/strata_tools/topography_relaxation.py)
checks itself: the closed form of a free-slip layer,
tau = (2 eta k / (rho g)) (cosh kH sinh kH + kH) / sinh^2 kH; the deep limit
2 eta k / (rho g) with either bottom; a layer split in two identical layers;
sticky air of vanishing viscosity and the free surface; all to 1e-9. The
flexure of an elastic plate: its thin-plate limit (k h = 3.1e-3) to 1e-5,
the thick plate's correction of order (k h)^2 (its ratio to (k h)^2 the
same to 1% at k h = 3.1e-2 and 0.31), and the fluid's vanishing viscosity
(1e-10 and 1e-12 of (k h)^3 mu: the same deflection to 1e-7)."""

import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks  # noqa: E402
from strata_tools import topography_relaxation as tr  # noqa: E402


def close(a, b):
    return abs(a / b - 1) <= 1e-9


def main():
    c = checks.Checks()
    k, eta, rho, g = 2 * math.pi, 3.0, 2.0, 5.0
    for kh in (0.5, 1.0, math.pi, 5.0):
        h = kh / k
        closed = (2 * eta * k / (rho * g)) * (math.cosh(kh) * math.sinh(kh) + kh) / math.sinh(kh) ** 2
        tau = tr.relaxation_time(k, [h], [eta], rho, g, "free slip")
        c.check(close(tau, closed), "free slip, kH = %g: %.12g, closed form %.12g" % (kh, tau, closed))
    deep = tr.half_space_time(k, eta, rho, g)
    for bottom in ("free slip", "no slip"):
        tau = tr.relaxation_time(k, [3.0], [eta], rho, g, bottom)
        c.check(close(tau, deep), "%s, kH = %g: %.12g, deep limit %.12g" % (bottom, 3 * k, tau, deep))
    one = tr.relaxation_time(k, [0.4], [eta], rho, g)
    two = tr.relaxation_time(k, [0.1, 0.3], [eta, eta], rho, g)
    c.check(close(two, one), "two identical layers %.12g, one %.12g" % (two, one))
    lid = tr.relaxation_time(k, [0.3, 0.1], [eta, 100 * eta], rho, g)
    air = tr.relaxation_time(k, [0.3, 0.1], [eta, 100 * eta], rho, g, air=(0.2, 1e-12 * eta))
    c.check(close(air, lid), "sticky air of viscosity 1e-12 %.12g, free surface %.12g" % (air, lid))
    # Plates of the same bending stiffness D = mu h^3 / 3, h = 250 m to 25 km.
    k, rho, g, q0 = 2 * math.pi / 5e5, 3300.0, 10.0, 3.3e7
    correction = []
    for h in (250.0, 2.5e3, 2.5e4):
        mu = 5e11 * (2.5e4 / h) ** 3
        thin = tr.thin_plate_deflection(k, h, mu, rho, g, q0)
        plate = tr.plate_deflection(k, h, mu, 5e5, rho, g, q0)
        correction.append((plate / thin - 1) / (k * h) ** 2)
        if h == 250.0:
            c.check(abs(plate / thin - 1) <= 1e-5,
                    "plate of k h = %.1e: %.9g, thin plate %.9g" % (k * h, plate, thin))
        if h == 2.5e4:
            finer = tr.plate_deflection(k, h, mu, 5e5, rho, g, q0, fluid=1e-12)
            c.check(abs(plate / finer - 1) <= 1e-7,
                    "fluid of 1e-10 (k h)^3 mu: %.9g, of 1e-12: %.9g" % (plate, finer))
    c.check(abs(correction[2] / correction[1] - 1) <= 1e-2,
            "thick plate: (w / w_thin - 1) / (k h)^2 = %.4f at k h = %.2g, %.4f at %.2g"
            % (correction[1], k * 2.5e3, correction[2], k * 2.5e4))
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

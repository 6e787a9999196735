#!/usr/bin/env python3
"""The linear relaxation solution (contrib/strata_tools/topography_relaxation.py)
checks itself: the closed form of a free-slip layer,
tau = (2 eta k / (rho g)) (cosh kH sinh kH + kH) / sinh^2 kH; the deep limit
2 eta k / (rho g) with either bottom; a layer split in two identical layers;
sticky air of vanishing viscosity and the free surface; all to 1e-9."""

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
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""A dense layer at rest (prm/hydrostatic.prm): the exact velocity is zero.
Asserts round-off velocity (vrms below --tolerance, the velocity scale being
delta_rho g L^2 / eta = 1) for the given element and weight schemes, and
prints what the other schemes give."""

import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run  # noqa: E402


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--element", default="Q1-P0")
    ap.add_argument("--exact", nargs="+", required=True,
                    help="schemes that must give round-off ('none': no particles)")
    ap.add_argument("--report", nargs="*", default=[], help="schemes only reported")
    ap.add_argument("--tolerance", type=float, default=1e-11)
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    c = checks.Checks()
    with tempfile.TemporaryDirectory() as tmp:
        for scheme in a.exact + a.report:
            particles = ("Particles/Particles per cell=0" if scheme == "none"
                         else "Particles/Weights=" + scheme)
            vrms = strata.statistics(tmp, ["Discretization/Stokes element=" + a.element, particles],
                                     fields=False)[-1]["vrms"]
            if scheme in a.exact:
                c.check(vrms <= a.tolerance,
                        "%-10s vrms %.3e (at most %.0e)" % (scheme, vrms, a.tolerance))
            else:
                print("info %-10s vrms %.3e" % (scheme, vrms))
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

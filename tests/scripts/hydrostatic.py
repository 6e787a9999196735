#!/usr/bin/env python3
"""A dense layer at rest (prm/hydrostatic.prm): the exact velocity is zero.
Asserts round-off velocity (vrms below --tolerance, the velocity scale being
delta_rho g L^2 / eta = 1) for the given element and weight schemes, and
prints what the other schemes give."""

import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import strata_run  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--strata", required=True)
    ap.add_argument("--prm", required=True)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--element", default="Q1-P0")
    ap.add_argument("--exact", nargs="+", required=True,
                    help="schemes that must give round-off ('none': no particles)")
    ap.add_argument("--report", nargs="*", default=[], help="schemes only reported")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--tolerance", type=float, default=1e-11)
    a = ap.parse_args()
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for scheme in a.exact + a.report:
            sets = a.set + ["Discretization/Stokes element=" + a.element,
                            "Output directory=" + tmp, "Output/Write fields=false"]
            sets.append("Particles/Particles per cell=0" if scheme == "none"
                        else "Particles/Weights=" + scheme)
            strata_run.run(a.strata, a.prm, a.np, a.mpiexec, sets)
            vrms = strata_run.read_statistics(tmp)[-1]["vrms"]
            if scheme in a.exact:
                ok = vrms <= a.tolerance
                failures += not ok
                print("%s %-10s vrms %.3e (at most %.0e)" % ("ok  " if ok else "FAIL", scheme, vrms, a.tolerance))
            else:
                print("info %-10s vrms %.3e" % (scheme, vrms))
    print("%d failure(s)" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

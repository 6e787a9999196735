#!/usr/bin/env python3
"""An elastic block with viscosity averaging (issue 14): the default scene
(a stiff block sinking through a fluid) with the block viscous and with the
block viscoelastic (Maxwell time 200 at dte = 200, about one step), each with
harmonic averaging and without. An elastic block this stiff sinks about as a
viscous one does; averaging must not change that. The test compares the
ratio of the largest velocities (elastic / viscous) with harmonic averaging
against the same ratio without averaging: within --ratio of each other."""

import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import options, run  # noqa: E402


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--ratio", type=float, default=1.3)
    ap.add_argument("--steps", type=int, default=10)
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    base = ["Geometry/Global refinement=4", "Output/Write fields=false",
            "Time/Maximum number of steps=%d" % a.steps]
    elastic = ["Materials/Rheology=fluid: viscous, block: viscous+elastic",
               "Materials/Shear modulus=block: 0.5", "Materials/Elastic time step=200"]
    speeds = {}
    with tempfile.TemporaryDirectory() as tmp:
        for averaging in ["harmonic", "none"]:
            for law, extra in [("viscous", []), ("elastic", elastic)]:
                rows = strata.statistics(os.path.join(tmp, averaging + "-" + law),
                                         base + extra + ["Materials/Viscosity averaging=" + averaging])
                speeds[averaging, law] = max(r["max_velocity"] for r in rows)
                print("%-8s %-7s largest velocity %.4e" % (averaging, law, speeds[averaging, law]))
    ratio = {av: speeds[av, "elastic"] / speeds[av, "viscous"] for av in ["harmonic", "none"]}
    change = max(ratio["harmonic"] / ratio["none"], ratio["none"] / ratio["harmonic"])
    ok = change <= a.ratio
    print("elastic / viscous: %.4f with harmonic averaging, %.4f without; %s within %.2fx"
          % (ratio["harmonic"], ratio["none"], "ok" if ok else "FAIL: not", a.ratio))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

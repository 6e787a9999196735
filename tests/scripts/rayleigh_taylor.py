#!/usr/bin/env python3
"""The isoviscous Rayleigh-Taylor benchmark (prm/rayleigh-taylor.prm,
contrib/strata_tools/rayleigh_taylor.py) in two checks.

Without --courant: one run (the --set arguments); its first maximum of vrms
and the time of it within --vrms-tolerance and --time-tolerance (relative)
of the published reference (van Keken et al. 1997: 3.0916e-3 at t =
208.99).

With --courant COARSE FINE: the particles' velocity in time. Three runs,
'Advection velocity = start of step' and 'extrapolated' at Courant number
COARSE, and an extrapolated reference at FINE; the extrapolated run's
differences from the reference (peak time, and vrms at --at) at most
--ratio times those of the start-of-step run.
"""

import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, rayleigh_taylor, run  # noqa: E402


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--vrms-tolerance", type=float)
    ap.add_argument("--time-tolerance", type=float)
    ap.add_argument("--courant", type=float, nargs=2, metavar=("COARSE", "FINE"))
    ap.add_argument("--at", type=float, default=200)
    ap.add_argument("--ratio", type=float)
    a = ap.parse_args()
    c = checks.Checks()
    strata = run.Strata.from_args(a)
    with tempfile.TemporaryDirectory() as tmp:
        if a.courant is None:
            rows = strata.statistics(os.path.join(tmp, "run"), fields=False)
            (t, v), (ev, et) = rayleigh_taylor.peak(rows), rayleigh_taylor.errors(rows)
            ref = rayleigh_taylor.REFERENCE
            c.check(abs(ev) <= a.vrms_tolerance,
                    "first maximum of vrms %.5e, published %.5e: %+.2f%% (at most %g%%)"
                    % (v, ref["vrms"], 100 * ev, 100 * a.vrms_tolerance))
            c.check(abs(et) <= a.time_tolerance,
                    "at t = %.2f, published %.2f: %+.2f%% (at most %g%%)"
                    % (t, ref["time"], 100 * et, 100 * a.time_tolerance))
            return c.finish()

        def at(name, velocity, courant):
            rows = strata.statistics(os.path.join(tmp, name), [
                "Particles/Advection velocity=" + velocity, "Time/Courant number=%g" % courant],
                fields=False)
            return rayleigh_taylor.peak(rows)[0], rayleigh_taylor.value_at(rows, a.at)

        coarse, fine = a.courant
        frozen = at("start", "start of step", coarse)
        extrapolated = at("extrapolated", "extrapolated", coarse)
        reference = at("reference", "extrapolated", fine)
    for k, what in enumerate(["time of the first maximum of vrms", "vrms at t = %g" % a.at]):
        d_frozen = abs(frozen[k] - reference[k]) / reference[k]
        d_extrapolated = abs(extrapolated[k] - reference[k]) / reference[k]
        c.check(d_extrapolated <= a.ratio * d_frozen,
                "%s at Courant number %g, relative to Courant number %g (%.6g): start of step "
                "%.6g (%.2e), extrapolated %.6g (%.2e; at most %g times the start of step's)"
                % (what, coarse, fine, reference[k], frozen[k], d_frozen, extrapolated[k],
                   d_extrapolated, a.ratio))
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

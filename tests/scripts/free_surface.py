#!/usr/bin/env python3
"""The free surface (doc/free-surface.md) in three checks.

--mode relaxation: one run of prm/benchmarks/topography-relaxation.prm
(Crameri et al. 2012, case 1; the --set arguments); the relaxation time of
its topography, the fit of ln(amplitude) over the run (half the difference
of the surface's highest and lowest points), within
--tolerance (relative) of the linear solution
(contrib/strata_tools/topography_relaxation.py). With --wavenumber K,
--depth H, --viscosity ETA, --density RHO, --gravity G and --bottom
(no slip | free slip) for another uniform layer instead of case 1;
with --particles-lost, also no particle lost at any step. With
--diffusivity KAPPA the surface's height also diffuses (Free surface/
Topography diffusivity): the cosine then decays at 1/tau + kappa k^2, and
the backward Euler step of the diffusion makes that, per step dt,
1/tau + ln(1 + dt kappa k^2) / dt, which is what is asserted (the
continuous rate is printed beside it).

--mode loading: case 1's set-up without its topography, loaded by the
pressure q0 cos(k x) on the surface (Free surface/Surface load), q0 =
rho g h0: the surface sinks under the load towards -h0 cos(k x), its
amplitude A(t) = h0 (1 - exp(-t / tau)) with the relaxation time of case 1;
the fit of ln(h0 - A) within --tolerance of tau. And the balanced surface:
the initial topography -h0 cos(k x) under the same load carries it, so its
amplitude stays h0 to --agreement (relative) over 10 kyr (with the load's
sign wrong it would fall to 126 m in that time).

--mode flexure: one run of prm/benchmarks/plate-flexure.prm (the --set
arguments): the surface's final amplitude within --tolerance (relative) of
the deflection of the elastic plate over a relaxed fluid
(topography_relaxation.plate_deflection) for --plate H, --shear-modulus
MU, --depth, --density, --gravity, --wavelength, --load Q0; the thin-plate
value printed beside it; no particle lost.

--mode time-order: three runs with --steps DT DT/2 DT/4 (Time/Fixed time
step) and the order of the time error from the final amplitudes,
log2((A1 - A2) / (A2 - A3)) of the final amplitudes, within [--min-order, --max-order].

--mode stability: at --unstable DT a run must stop with exit status 3 and
the message of the unstable surface naming the step, its statistics kept;
at --stable DT (as many as given) a run must reach its end with no particle
lost and, at its end, the surface's highest and lowest points within
--agreement (relative to the largest topography) of those of a run at
--reference DT. --unstable-set: a --set argument of the unstable run only
(e.g. Free surface/Stabilisation theta=0).
"""

import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run, statistics  # noqa: E402
from strata_tools import topography_relaxation as tr  # noqa: E402


def lost(rows):
    return sum(int(float(r["particles_lost"])) for r in rows if "particles_lost" in r)


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--mode", choices=["relaxation", "loading", "flexure", "time-order", "stability"],
                    required=True)
    ap.add_argument("--tolerance", type=float)
    ap.add_argument("--wavenumber", type=float)
    ap.add_argument("--depth", type=float)
    ap.add_argument("--viscosity", type=float, default=1)
    ap.add_argument("--density", type=float, default=1)
    ap.add_argument("--gravity", type=float, default=1)
    ap.add_argument("--bottom", default="no slip")
    ap.add_argument("--top", type=float, help="the box top (m), for --mode stability; 5e5")
    ap.add_argument("--particles-lost", action="store_true")
    ap.add_argument("--diffusivity", type=float, default=0.0)
    ap.add_argument("--plate", type=float)
    ap.add_argument("--shear-modulus", type=float)
    ap.add_argument("--wavelength", type=float)
    ap.add_argument("--load", type=float)
    ap.add_argument("--steps", type=float, nargs=3)
    ap.add_argument("--min-order", type=float)
    ap.add_argument("--max-order", type=float)
    ap.add_argument("--unstable", type=float)
    ap.add_argument("--stable", type=float, nargs="*", default=[])
    ap.add_argument("--reference", type=float)
    ap.add_argument("--agreement", type=float)
    ap.add_argument("--unstable-set", action="append", default=[])
    a = ap.parse_args()
    c = checks.Checks()
    strata = run.Strata.from_args(a)
    with tempfile.TemporaryDirectory() as tmp:
        if a.mode == "relaxation":
            if a.wavenumber:
                k = a.wavenumber
                exact = tr.relaxation_time(k, [a.depth], [a.viscosity], a.density,
                                           a.gravity, a.bottom)
            else:
                k = 2 * math.pi / tr.CRAMERI_CASE_1["wavelength"]
                exact = tr.case_time(tr.CRAMERI_CASE_1)
            extra = ["Free surface/Topography diffusivity=%r" % a.diffusivity] if a.diffusivity else []
            rows = strata.statistics(os.path.join(tmp, "run"), extra, fields=False)
            tau = tr.measured_time(rows)
            if a.diffusivity:
                rate = a.diffusivity * k * k
                dt = float(rows[1]["dt"])
                continuous = 1 / (1 / exact + rate)
                exact = 1 / (1 / exact + math.log1p(dt * rate) / dt)
                print("with diffusion (kappa k^2 = %.4g /s, dt = %g s): continuous tau %.6g "
                      "(measured %+.2f%%), backward Euler's %.6g"
                      % (rate, dt, continuous, 100 * (tau / continuous - 1), exact))
            c.check(abs(tau / exact - 1) <= a.tolerance,
                    "relaxation time %.6g, linear solution %.6g: %+.2f%% (at most %g%%)"
                    % (tau, exact, 100 * (tau / exact - 1), 100 * a.tolerance))
            if a.particles_lost:
                c.check(lost(rows) == 0, "%d particles lost over %d steps" % (lost(rows), len(rows) - 1))
            return c.finish()

        if a.mode == "loading":
            case = tr.CRAMERI_CASE_1
            h0, k = case["h0"], 2 * math.pi / case["wavelength"]
            load = "Free surface/Surface load=%r*cos(%r*x)" % (case["rho"] * case["g"] * h0, k)
            rows = strata.statistics(os.path.join(tmp, "loading"),
                                     [load, "Free surface/Initial topography=0"], fields=False)
            t = [float(r["time"]) for r in rows]
            gap = [h0 - amp for amp in tr.amplitudes(rows)]
            keep = [i for i in range(len(gap)) if gap[i] >= h0 * math.exp(-3.0)]
            tau = tr.fit_relaxation_time([t[i] for i in keep], [gap[i] for i in keep])
            exact = tr.case_time(case)
            c.check(abs(tau / exact - 1) <= a.tolerance,
                    "loading: the surface approaches the load's equilibrium with tau %.6g, linear "
                    "solution %.6g: %+.2f%% (at most %g%%)"
                    % (tau, exact, 100 * (tau / exact - 1), 100 * a.tolerance))
            rows = strata.statistics(os.path.join(tmp, "balanced"),
                                     [load, "Free surface/Initial topography=%r*cos(%r*x)" % (-h0, k),
                                      "Time/End time=3.15576e11"],
                                     fields=False)
            drift = max(abs(amp / h0 - 1) for amp in tr.amplitudes(rows))
            c.check(drift <= a.agreement,
                    "balanced: the topography that carries the load stays, its amplitude within "
                    "%.2e of h0 over %d steps (at most %g)" % (drift, len(rows) - 1, a.agreement))
            return c.finish()

        if a.mode == "flexure":
            k = 2 * math.pi / a.wavelength
            rho, g = a.density, a.gravity
            exact = tr.plate_deflection(k, a.plate, a.shear_modulus, a.depth, rho, g, a.load)
            thin = tr.thin_plate_deflection(k, a.plate, a.shear_modulus, rho, g, a.load)
            rows = strata.statistics(os.path.join(tmp, "run"), fields=False)
            amplitude = tr.amplitudes(rows)[-1]
            c.check(abs(amplitude / exact - 1) <= a.tolerance,
                    "deflection at t = %g: %.6g m, elastic plate %.6g (%+.3f%%, at most %g%%); "
                    "thin plate %.6g (%+.2f%%)"
                    % (float(rows[-1]["time"]), amplitude, exact, 100 * (amplitude / exact - 1),
                       100 * a.tolerance, thin, 100 * (amplitude / thin - 1)))
            c.check(lost(rows) == 0, "%d particles lost over %d steps" % (lost(rows), len(rows) - 1))
            return c.finish()

        if a.mode == "time-order":
            h = []
            for k, dt in enumerate(a.steps):
                rows = strata.statistics(os.path.join(tmp, "dt%d" % k), ["Time/Fixed time step=%r" % dt],
                                         fields=False)
                h.append(tr.amplitudes(rows)[-1])
                print("dt %g: final amplitude %.9g at t = %g" % (dt, h[-1], float(rows[-1]["time"])))
            order = math.log2(abs(h[0] - h[1]) / abs(h[1] - h[2]))
            c.check(a.min_order <= order <= a.max_order,
                    "order of the time error %.3f (within [%g, %g])" % (order, a.min_order, a.max_order))
            return c.finish()

        top = a.top if a.top is not None else 5e5
        if a.unstable:
            out = os.path.join(tmp, "unstable")
            p = strata.run(["Time/Fixed time step=%r" % a.unstable, "Output directory=" + out,
                            "Output/Write fields=false"] + a.unstable_set, check=False)
            c.check(p.returncode == 3, "dt %g: exit status %d (3: the run stopped)" % (a.unstable, p.returncode))
            tag = "strata: the run stopped: the free surface became unstable"
            c.check(p.stderr.count(tag) == 1 and "step " in p.stderr,
                    "dt %g: one message from rank 0 naming the step: %r"
                    % (a.unstable, run.message(p.stderr)))
            c.check("Traceback" not in p.stderr and "nan" not in p.stdout.lower(),
                    "dt %g: no NaN and no backtrace in the output" % a.unstable)
            rows = statistics.read(out)
            c.check(len(rows) > 1, "dt %g: statistics.csv kept (%d steps)" % (a.unstable, len(rows) - 1))
        def extremes(dt):
            rows = strata.statistics(os.path.join(tmp, "dt%g" % dt), ["Time/Fixed time step=%r" % dt],
                                     fields=False)
            end = rows[-1]
            return rows, (float(end["surface_max"]) - top, float(end["surface_min"]) - top)

        if a.stable:
            _, reference = extremes(a.reference)
            scale = max(abs(x) for x in reference)
            print("dt %g (reference): topography at the end %.5g m, %.5g m" % ((a.reference,) + reference))
        for dt in a.stable:
            rows, ends = extremes(dt)
            c.check(lost(rows) == 0, "dt %g: %d steps to t = %g, %d particles lost"
                    % (dt, len(rows) - 1, float(rows[-1]["time"]), lost(rows)))
            worst = max(abs(x - y) for x, y in zip(ends, reference)) / scale
            c.check(worst <= a.agreement,
                    "dt %g: topography at the end %.5g m, %.5g m: within %.2f%% of the reference's "
                    "largest (at most %g%%)" % (dt, ends[0], ends[1], 100 * worst, 100 * a.agreement))
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

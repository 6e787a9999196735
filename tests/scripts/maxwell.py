#!/usr/bin/env python3
"""Maxwell viscoelastic stress on particles against analytic curves
(prm/maxwell-buildup.prm, nondimensional: eta = mu = 1, strain rate e).

Modes:
  buildup: tau_xx(t) = 2 eta e (1 - exp(-t/alpha)), capped at --yield;
  relax:   tau_xx(t) = tau0 exp(-t/alpha) at zero strain rate;
  rotation: tau0 = diag(s, -s), s = 1e-3, rotating rigidly at omega = 1 with
           relaxation time --alpha: tau_xx = s cos(2t) e^(-t/alpha),
           tau_xy = s sin(2t) e^(-t/alpha); the error is relative to s
           (prm/jaumann-rotation.prm);
  layered: simple shear of two layers in series (prm/maxwell-layered-shear.prm,
           --layers y0 eta1 eta2 --velocity V, box height 1, alpha = 1):
           tau_xy(t) = eta_H V (1 - exp(-t)), eta_H = 1 / (y0/eta1 + (1-y0)/eta2),
           checked for the mean (stress_xy_mean) and for every particle
           (stress_II_max, which is |tau_xy| when tau_xy is the only component).
For each time step in --dt the largest relative error over the curve
(t > 0) is printed; --max-error asserts a bound for every dt, --order
asserts the observed order between the first two dt values.

--dte sets an elastic time step longer than dt (buildup mode): each step
moves the stored stress dt/dte of the way to the stress of an elastic step
(doc/method.md section 5.3, eq. 30). Under constant pure shear the update
of one elastic step is tau_new - tau_inf = E (tau_t - tau_inf), with
tau_inf = 2 eta e and E = exp(-dte/alpha) (exponential) or 1/(1 + dte/alpha)
(paper), so after n steps tau = tau_inf (1 - q^n), q = 1 - (dt/dte)(1 - E):
the scheme's own curve, in closed form. --scheme-tolerance asserts the
particle stress on it (relative, every step); the error against the
analytic curve is then the scheme's, printed with its predicted value."""

import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run  # noqa: E402


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--mode", choices=["buildup", "relax", "rotation", "layered"],
                    default="buildup")
    ap.add_argument("--layers", type=float, nargs=3, metavar=("Y0", "ETA1", "ETA2"),
                    default=[0.4375, 1, 10], help="layered mode: interface and viscosities")
    ap.add_argument("--velocity", type=float, default=1e-5, help="layered mode: top velocity")
    ap.add_argument("--alpha", type=float, default=1.0, help="relaxation time (rotation mode)")
    ap.add_argument("--scheme", default="exponential")
    ap.add_argument("--dt", type=float, nargs="+", required=True, help="in units of alpha")
    ap.add_argument("--strain-rate", type=float, default=1e-3)
    ap.add_argument("--yield-stress", type=float, default=0)
    ap.add_argument("--dte", type=float, help="elastic time step (> dt), buildup mode")
    ap.add_argument("--scheme-tolerance", type=float,
                    help="with --dte: largest relative distance from the scheme's own curve")
    ap.add_argument("--max-error", type=float)
    ap.add_argument("--order", type=float)
    ap.add_argument("--order-tolerance", type=float, default=0.15)
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    e, tau0 = a.strain_rate, 1.0
    c = checks.Checks()
    errors = []
    with tempfile.TemporaryDirectory() as tmp:
        for dt in a.dt:
            sets = ["Materials/Stress update=" + a.scheme, "Time/Fixed time step=%.17g" % dt]
            if a.dte:
                sets += ["Materials/Elastic time step=%.17g" % a.dte]
                E = math.exp(-a.dte) if a.scheme == "exponential" else 1 / (1 + a.dte)
                q = 1 - (dt / a.dte) * (1 - E)
            off_scheme, predicted = 0.0, 0.0
            if a.mode == "relax":
                sets += ["Materials/Initial stress=1; -1; 0"]
                for face in ["Left", "Right", "Bottom", "Top"]:
                    sets += ["Boundary conditions/%s=free slip" % face,
                             "Boundary conditions/%s velocity=" % face]
            if a.yield_stress > 0:
                sets += ["Materials/Rheology=viscous+elastic+plastic",
                         "Materials/Yield stress=%g" % a.yield_stress]
            worst, at = 0.0, 0.0
            for r in strata.statistics(tmp, sets):
                t = r["time"]
                if t <= 0:
                    continue
                if a.mode == "rotation":
                    decay = math.exp(-t / a.alpha)
                    s0 = 1e-3
                    err = math.hypot(r["stress_xx_mean"] - s0 * math.cos(2 * t) * decay,
                                     r["stress_xy_mean"] - s0 * math.sin(2 * t) * decay) / s0
                    if err > worst:
                        worst, at = err, t
                    continue
                if a.mode == "layered":
                    y0, eta1, eta2 = a.layers
                    exact = a.velocity / (y0 / eta1 + (1 - y0) / eta2) * (1 - math.exp(-t))
                    err = max(abs(r["stress_xy_mean"] - exact),
                              abs(r["stress_II_max"] - abs(exact))) / abs(exact)
                    if err > worst:
                        worst, at = err, t
                    continue
                if a.mode == "buildup":
                    exact = 2 * e * (1 - math.exp(-t))
                    if a.yield_stress > 0:
                        exact = min(exact, a.yield_stress)
                else:
                    exact = tau0 * math.exp(-t)
                err = abs(r["stress_xx_mean"] - exact) / abs(exact)
                if err > worst:
                    worst, at = err, t
                if a.dte and a.mode == "buildup":
                    scheme = 2 * e * (1 - q ** round(t / dt))
                    off_scheme = max(off_scheme, abs(r["stress_xx_mean"] - scheme) / abs(scheme))
                    predicted = max(predicted, abs(scheme - exact) / abs(exact))
            errors.append(worst)
            print("dt = %.4g: largest relative error %.3e (at t = %.4g)" % (dt, worst, at))
            if a.dte and a.mode == "buildup":
                print("  dte = %.4g (dt/dte = %.4g, q = %.8f): the scheme's own curve predicts "
                      "the error %.3e; largest distance of the particles from that curve %.3e"
                      % (a.dte, dt / a.dte, q, predicted, off_scheme))
                if a.scheme_tolerance is not None:
                    c.check(off_scheme <= a.scheme_tolerance,
                            "on the scheme's curve within %.1e" % a.scheme_tolerance)
                    c.check(abs(worst - predicted) <= a.scheme_tolerance * max(1.0, predicted)
                            + 1e-12, "error %.3e as predicted %.3e" % (worst, predicted))
            if a.max_error is not None:
                c.check(worst <= a.max_error, "at most %.1e" % a.max_error)
    if a.order is not None and len(errors) >= 2:
        order = math.log(errors[0] / errors[1]) / math.log(a.dt[0] / a.dt[1])
        c.check(abs(order - a.order) <= a.order_tolerance * a.order,
                "observed order %.3f, expected %g within %.0f%%"
                % (order, a.order, 100 * a.order_tolerance))
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

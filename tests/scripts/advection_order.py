#!/usr/bin/env python3
"""Order of the particle advection schemes on a rigid rotation
(prm/rigid-rotation.prm: the FE velocity is the exact rotation, so only the
time integration errs). For each scheme and each number of steps N per
revolution, run N steps of dt = 2 pi / N, match the particles of the first
and the last output by id and take the largest distance between a
particle's start and end among those starting within --radius of the
centre (they stay clear of the walls). The order between N and 2N is
log2(e_N / e_2N).

  advection_order.py --strata BIN --prm prm/rigid-rotation.prm --steps 64 128
                     --order Euler=1 RK2=2 RK4=4 [--order-tolerance 0.15]
                     [--max-error RK4=2e-6 ...]
"""

import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run, vtu  # noqa: E402


def pairs(specs):
    return {k: float(v) for k, v in (s.split("=") for s in specs)}


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--steps", type=int, nargs=2, required=True, help="N and 2N steps per revolution")
    ap.add_argument("--order", nargs="+", required=True, help="SCHEME=ORDER (Euler, RK2, RK4)")
    ap.add_argument("--order-tolerance", type=float, default=0.15)
    ap.add_argument("--max-error", nargs="*", default=[],
                    help="SCHEME=E: the error with 2N steps at most E")
    ap.add_argument("--radius", type=float, default=0.35)
    ap.add_argument("--omega", type=float, default=1.0)
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    orders, bounds = pairs(a.order), pairs(a.max_error)
    c = checks.Checks()
    for scheme, expected in orders.items():
        errors = []
        for n in a.steps:
            with tempfile.TemporaryDirectory() as tmp:
                strata.run(["Particles/Advection scheme=" + scheme,
                            "Time/Fixed time step=%.17g" % (2 * math.pi / a.omega / n),
                            "Time/Maximum number of steps=%d" % n, "Time/End time=0",
                            "Output directory=" + tmp])
                files = vtu.outputs(tmp, "particles")
                first, last = min(files), max(files)
                if last != n:
                    c.fail("%s: the last particle output is step %d, not %d" % (scheme, last, n))
                x0, d0 = vtu.read(files[first])
                x1, d1 = vtu.read(files[last])
                end = {int(i): x1[k] for k, i in enumerate(d1["id"])}
                worst, count = 0.0, 0
                for k, i in enumerate(d0["id"]):
                    if math.hypot(x0[k][0], x0[k][1]) > a.radius or int(i) not in end:
                        continue
                    count += 1
                    worst = max(worst, math.dist(x0[k][:2], end[int(i)][:2]))
            if count == 0:
                c.fail("%s: no particle within %g of the centre in both outputs" % (scheme, a.radius))
            errors.append(worst)
            print("%-5s N = %4d: largest distance after one revolution %.3e (%d particles)"
                  % (scheme, n, worst, count))
        order = math.log(errors[0] / errors[1]) / math.log(a.steps[1] / a.steps[0])
        c.check(abs(order - expected) <= a.order_tolerance * expected,
                "%s: observed order %.3f, expected %g within %.0f%%"
                % (scheme, order, expected, 100 * a.order_tolerance))
        if scheme in bounds:
            c.check(errors[1] <= bounds[scheme], "%s: error %.3e with N = %d at most %.2e"
                    % (scheme, errors[1], a.steps[1], bounds[scheme]))
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

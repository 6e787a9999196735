"""Error of prm/maxwell-buildup.prm against the analytic Maxwell build-up:
tau_xx(t) = 2 eta e (1 - exp(-t/alpha)) with eta = mu = alpha = 1."""

import math


def buildup(rows, strain_rate=1e-3):
    """The largest relative error of the mean tau_xx over the curve (t > 0)."""
    worst = 0.0
    for r in rows:
        t = r["time"]
        if t > 0:
            exact = 2 * strain_rate * (1 - math.exp(-t))
            worst = max(worst, abs(r["stress_xx_mean"] - exact) / exact)
    return worst

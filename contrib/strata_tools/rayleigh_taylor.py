"""The isoviscous Rayleigh-Taylor benchmark of van Keken et al. (1997, JGR
102, B10, 22477-22495), case 1a (prm/rayleigh-taylor.prm): the published
first maximum of vrms and its time, and how a run's statistics are reduced
to them.

  REFERENCE                  the best estimate and the other codes' values
  peak(rows)                 (time, vrms) of the first maximum of vrms
  value_at(rows, t)          vrms at time t (linear between the steps)
  growth_rate(rows, t0, t1)  the slope of ln vrms over [t0, t1]
  errors(rows)               relative errors of the peak's vrms and time
"""

import math

# The paper's comparison (its Table 2, as reprinted in the benchmark
# literature): HS, a finite-difference stream-function code with tracers on
# 81 x 81 points (extrapolated), is the reference; the other codes' finest
# values show the spread of the published answers.
REFERENCE = {"vrms": 3.0916e-3, "time": 208.99}
PUBLISHED = [
    ("HS 81x81 (reference)", 3.0916e-3, 208.99),
    ("CND 48x48", 3.0943e-3, 208.5),
    ("PvK 80x80 C1 elements", 3.091e-3, 207.05),
    ("Tackley & King 2003, 128x128, 40 tracers per cell", 3.102e-3, 209.2),
]
# Linear stability of the initial interface (the papers' growth rate).
GROWTH_RATE = 0.01094019


def _series(rows):
    t = [float(r["time"]) for r in rows]
    v = [float(r["vrms"]) for r in rows]
    return t, v


def peak(rows):
    """The largest vrms of the run (the first maximum, for runs that end
    before the second rise, t < 500) and its time, refined by the parabola
    through it and its two neighbours."""
    t, v = _series(rows)
    i = max(range(len(v)), key=lambda k: v[k])
    if i == 0 or i == len(v) - 1:
        raise ValueError("vrms has no interior maximum (the run ends at t = %g)" % t[-1])
    (t0, t1, t2), (v0, v1, v2) = t[i - 1:i + 2], v[i - 1:i + 2]
    # v = a (t - t1)^2 + b (t - t1) + v1 through the three points.
    d0, d2 = t0 - t1, t2 - t1
    a = ((v0 - v1) / d0 - (v2 - v1) / d2) / (d0 - d2)
    b = (v0 - v1) / d0 - a * d0
    if a >= 0:
        return t1, v1
    s = -b / (2 * a)
    return t1 + s, v1 + b * s / 2


def value_at(rows, time):
    t, v = _series(rows)
    for k in range(1, len(t)):
        if t[k] >= time:
            f = (time - t[k - 1]) / (t[k] - t[k - 1])
            return v[k - 1] + f * (v[k] - v[k - 1])
    raise ValueError("the run ends at t = %g, before t = %g" % (t[-1], time))


def growth_rate(rows, t0, t1):
    """Least-squares slope of ln vrms against time over the steps in [t0, t1]."""
    pts = [(float(r["time"]), math.log(float(r["vrms"]))) for r in rows
           if t0 <= float(r["time"]) <= t1]
    n = len(pts)
    mt = sum(p[0] for p in pts) / n
    ml = sum(p[1] for p in pts) / n
    return (sum((p[0] - mt) * (p[1] - ml) for p in pts)
            / sum((p[0] - mt) ** 2 for p in pts))


def errors(rows):
    """Relative errors of the peak's vrms and time against REFERENCE."""
    t, v = peak(rows)
    return v / REFERENCE["vrms"] - 1, t / REFERENCE["time"] - 1


def error(rows):
    """The larger of the two relative errors (a study's error)."""
    return max(abs(e) for e in errors(rows))

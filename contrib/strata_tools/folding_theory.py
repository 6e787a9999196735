#!/usr/bin/env python3
"""Linear (instantaneous) folding theory of one Newtonian viscous layer.

A layer of thickness h and viscosity eta_l lies in a matrix of viscosity
eta_m (R = eta_l / eta_m). It is centred on y = 0, and there may be rigid
free-slip walls at y = +-(h/2 + d). The basic state is layer-parallel pure
shear u = -e x, v = e y (e > 0 is the shortening rate). Both interfaces are
perturbed in phase, y = +-h/2 + A cos(k x), and the module computes

    q = (cos(kx) amplitude of the perturbation v at y = +-h/2) / (A e),

which leaves out the kinematic term e A that the basic flow adds to dA/dt.
q > 0 means growth. doc/folding.md gives the derivation.

Variables are scaled with h = 1, e = 1 and eta_m = 1, so kh is the wavenumber
and d/h the distance from an interface to its wall.

    thick_plate_growth_rate(kh, R, d_over_h=math.inf)   linear solve
    infinite_matrix_growth_rate(kh, R)                  closed form, d = inf
    thin_plate_growth_rate(kh, R)                       4 R kh / (R kh^3/3 + 4)
    dominant_wavelength(R, d_over_h=math.inf, theory="thick")

d_over_h is a number (math.inf allowed) or, in dominant_wavelength and the
table, the string "lambda/2" (walls at d = lambda/2 from the interfaces) or a
function of lambda/h.

    python3 tests/scripts/folding_theory.py           prints the table
    python3 tests/scripts/folding_theory.py --check   runs self_test(); exit status 1 on failure

(that script calls main() of this module, contrib/strata_tools/folding_theory.py,
which tests/scripts/folding_growth.py and contrib/folding_figures.py import).

numpy does the linear solve when it can be imported. Otherwise a small
Gaussian elimination does it, so the module also runs with a bare python3.
"""

import math
import sys

try:
    import numpy as _np
except ImportError:  # the module still works, only more slowly
    _np = None

HALF_WAVELENGTH = "lambda/2"


# --------------------------------------------------------------------------
# linear algebra
# --------------------------------------------------------------------------

def _solve_python(a, b):
    """Solve a x = b by Gaussian elimination with partial pivoting (lists)."""
    n = len(b)
    m = [list(map(float, row)) + [float(b[i])] for i, row in enumerate(a)]
    for col in range(n):
        piv = max(range(col, n), key=lambda i: abs(m[i][col]))
        if m[piv][col] == 0.0:
            raise ZeroDivisionError("singular system")
        m[col], m[piv] = m[piv], m[col]
        for i in range(col + 1, n):
            f = m[i][col] / m[col][col]
            if f != 0.0:
                for j in range(col, n + 1):
                    m[i][j] -= f * m[col][j]
    x = [0.0] * n
    for i in range(n - 1, -1, -1):
        s = m[i][n] - sum(m[i][j] * x[j] for j in range(i + 1, n))
        x[i] = s / m[i][i]
    return x


def _solve(a, b, use_numpy=True):
    """Solve a x = b after scaling every row to unit largest entry."""
    a2, b2 = [], []
    for row, rhs in zip(a, b):
        s = max(abs(v) for v in row)
        a2.append([v / s for v in row])
        b2.append(rhs / s)
    if use_numpy and _np is not None:
        return [float(v) for v in _np.linalg.solve(_np.array(a2), _np.array(b2))]
    return _solve_python(a2, b2)


# --------------------------------------------------------------------------
# basis functions of the stream function psi = f(y) sin(kx)
# --------------------------------------------------------------------------
# Each basis function is given as the tuple (f, f', f'', f''') at the upper
# interface y = h/2 = 1/2. Every one solves f'''' - 2 k^2 f'' + k^4 f = 0.

def solve_linear(a, b):
    """Solve a small dense system a x = b (lists; rows scaled to unit
    largest entry, numpy when available)."""
    return _solve(a, b)


def _layer_basis(k):
    """Even layer solutions cosh(ky)/cosh(k/2) and y sinh(ky)/cosh(k/2)."""
    hh = 0.5
    t = math.tanh(k * hh)
    p1 = (1.0, k * t, k * k, k ** 3 * t)
    p2 = (hh * t, t + k * hh, 2 * k + k * k * hh * t, 3 * k * k * t + k ** 3 * hh)
    return p1, p2


def _sinh_minus_x(x):
    """sinh(x) - x without cancellation at small x."""
    if x < 0.1:
        x2 = x * x
        return x * x2 / 6.0 * (1 + x2 / 20.0 * (1 + x2 / 42.0 * (1 + x2 / 72.0)))
    return math.sinh(x) - x


def _one_minus_x_over_sinh(x):
    """1 - x / sinh(x) without cancellation at small x."""
    if x > 700.0:
        return 1.0
    return _sinh_minus_x(x) / math.sinh(x)


def _matrix_basis(k, d):
    """Upper-matrix solutions that satisfy the wall conditions.

    With t = y - h/2 - d (t = 0 at the wall), v = 0 and sigma_xy = 0 there
    mean f(0) = f''(0) = 0, so f is odd in t:
        g3 = sinh(kt) / cosh(kd)
        g4 = [t cosh(kt) - d coth(kd) sinh(kt)] / cosh(kd).
    g4 contains a multiple of g3 so that the values stay of order one for
    large kd. For d -> inf they become -e^{-ks} and s e^{-ks} (s = y - h/2),
    the decaying solutions.
    """
    if math.isinf(d):
        tau, one_minus_r = 1.0, 1.0
    else:
        tau = math.tanh(k * d)
        one_minus_r = _one_minus_x_over_sinh(2 * k * d)
    r = 1.0 - one_minus_r  # 2kd / sinh(2kd)
    g3 = (-tau, k, -k * k * tau, k ** 3)
    g4 = (0.0, one_minus_r, -2 * k * tau, k * k * (3.0 - r))
    return g3, g4


def _shear(p, k):
    """sigma_xy / (eta sin kx) = f'' + k^2 f."""
    return p[2] + k * k * p[0]


def _normal(p, k):
    """sigma_yy / (eta cos kx) = (f''' - 3 k^2 f') / k (the 1/k is dropped here)."""
    return p[3] - 3 * k * k * p[1]


def _check_args(kh, R, d_over_h):
    if not (kh > 0 and math.isfinite(kh)):
        raise ValueError("kh must be positive and finite, got %r" % (kh,))
    if not (R > 0 and math.isfinite(R)):
        raise ValueError("R must be positive and finite, got %r" % (R,))
    if not d_over_h > 0:
        raise ValueError("d/h must be positive, got %r" % (d_over_h,))


def _interface_system(k, R, d):
    """The four interface conditions at y = h/2 (A = e = h = eta_m = 1).

    Unknowns: layer coefficients (a, b), matrix coefficients (c, d).
      v continuous         f_l   = f_m
      u continuous         f_l'  = f_m'
      shear traction       R (f_l'' + k^2 f_l) - (f_m'' + k^2 f_m) = 4 k (R - 1)
      normal traction      R (f_l''' - 3k^2 f_l') - (f_m''' - 3k^2 f_m') = 0
    The right-hand side 4k(R-1) is the basic-state stress jump on the sloping
    interface, zeta' [sigma0_xx - sigma0_yy] = (-k sin kx)(-4 (R - 1)).
    """
    p1, p2 = _layer_basis(k)
    g3, g4 = _matrix_basis(k, d)
    a = [
        [p1[0], p2[0], -g3[0], -g4[0]],
        [p1[1], p2[1], -g3[1], -g4[1]],
        [R * _shear(p1, k), R * _shear(p2, k), -_shear(g3, k), -_shear(g4, k)],
        [R * _normal(p1, k), R * _normal(p2, k), -_normal(g3, k), -_normal(g4, k)],
    ]
    b = [0.0, 0.0, 4.0 * k * (R - 1.0), 0.0]
    return a, b, p1, p2, g3, g4


def thick_plate_growth_rate(kh, R, d_over_h=math.inf, _use_numpy=True):
    """q = (perturbation dA/dt) / (A e) of the folding mode (linear solve).

    kh: wavenumber times layer thickness; R = eta_layer / eta_matrix;
    d_over_h: distance from each interface to its free-slip wall in units of h
    (math.inf: unbounded matrix).
    """
    _check_args(kh, R, d_over_h)
    a, b, p1, p2, _, _ = _interface_system(kh, R, d_over_h)
    x = _solve(a, b, _use_numpy)
    f_interface = x[0] * p1[0] + x[1] * p2[0]
    # v = -d psi/dx = -k f cos(kx)
    return -kh * f_interface


def infinite_matrix_growth_rate(kh, R):
    """Closed form of thick_plate_growth_rate(kh, R, math.inf):

    q = 2 R (R - 1) kh / [(R^2 + 1) sinh kh + 2 R cosh kh - (R^2 - 1) kh]
      = 4 R (R - 1) kh / [(R + 1)^2 e^kh - (R - 1)^2 e^-kh - 2 (R^2 - 1) kh].
    The denominator is evaluated as a sum of positive terms
    (R^2 + 1)(sinh kh - kh) + 2 kh + 2 R cosh kh, or, for large kh, in the
    second form divided by e^kh, so neither cancels nor overflows.
    """
    _check_args(kh, R, math.inf)
    x = kh
    if x < 20.0:
        den = (R * R + 1) * _sinh_minus_x(x) + 2 * x + 2 * R * math.cosh(x)
        return 2 * R * (R - 1) * x / den
    ex = math.exp(-x)
    den = (R + 1) ** 2 - (R - 1) ** 2 * ex * ex - 2 * (R * R - 1) * x * ex
    return 4 * R * (R - 1) * x * ex / den


def thin_plate_growth_rate(kh, R):
    """Thin-plate (Biot) growth rate 4 R kh / (R kh^3 / 3 + 4)."""
    return 4.0 * R * kh / (R * kh ** 3 / 3.0 + 4.0)


def _d_of_lambda(d_over_h, lam):
    if d_over_h == HALF_WAVELENGTH:
        return lam / 2.0
    if callable(d_over_h):
        return d_over_h(lam)
    return d_over_h


def growth_rate(lam_over_h, R, d_over_h=math.inf, theory="thick"):
    """q at wavelength lambda/h for theory "thick" or "thin" (thin ignores d)."""
    kh = 2 * math.pi / lam_over_h
    if theory == "thin":
        return thin_plate_growth_rate(kh, R)
    if theory != "thick":
        raise ValueError("theory must be 'thick' or 'thin', got %r" % (theory,))
    return thick_plate_growth_rate(kh, R, _d_of_lambda(d_over_h, lam_over_h))


def dominant_wavelength(R, d_over_h=math.inf, theory="thick", rtol=1e-9):
    """lambda/h at which q is largest (needs R > 1).

    A log-spaced scan brackets the maximum and a golden-section search on
    log(lambda) refines it to rtol. Rounding in q limits the result to about
    1e-8 relative, well within the 1e-6 aimed at.
    """
    if not R > 1:
        raise ValueError("no growing fold for R <= 1")

    def neg_q(log_lam):
        return -growth_rate(math.exp(log_lam), R, d_over_h, theory)

    centre = math.log(2 * math.pi * (R / 6.0) ** (1.0 / 3.0))
    lo, hi, n = centre - math.log(50.0), centre + math.log(50.0), 241
    grid = [lo + (hi - lo) * i / (n - 1) for i in range(n)]
    vals = [neg_q(g) for g in grid]
    i = min(range(n), key=vals.__getitem__)
    if i == 0 or i == n - 1:
        raise RuntimeError("maximum of q not bracketed (R = %g)" % R)
    a, b = grid[i - 1], grid[i + 1]
    inv_phi = (math.sqrt(5.0) - 1) / 2
    c, d = b - inv_phi * (b - a), a + inv_phi * (b - a)
    fc, fd = neg_q(c), neg_q(d)
    while b - a > rtol:
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - inv_phi * (b - a)
            fc = neg_q(c)
        else:
            a, c, fc = c, d, fd
            d = a + inv_phi * (b - a)
            fd = neg_q(d)
    return math.exp(0.5 * (a + b))


# --------------------------------------------------------------------------
# an independent solve for the self test: six unknowns, plain exponentials
# --------------------------------------------------------------------------

def _growth_rate_six_unknowns(kh, R, d_over_h):
    """Same problem with f_m = (c1 + c2 s) e^{-ks} + (c3 + c4 (s - d)) e^{k(s-d)}
    (s = y - h/2) and the two wall conditions as explicit equations. It is
    used only to check the wall-adapted basis, for moderate kd."""
    k, d = kh, d_over_h
    E = math.exp(-k * d)
    p1, p2 = _layer_basis(k)
    m_if = [
        (1.0, -k, k * k, -k ** 3),
        (0.0, 1.0, -2 * k, 3 * k * k),
        (E, E * k, E * k * k, E * k ** 3),
        (-d * E, E * (1 - k * d), E * (2 * k - k * k * d), E * (3 * k * k - k ** 3 * d)),
    ]
    m_wall = [(E, k * k * E), (d * E, E * (k * k * d - 2 * k)), (1.0, k * k), (0.0, 2 * k)]
    a = [
        [p1[0], p2[0]] + [-m[0] for m in m_if],
        [p1[1], p2[1]] + [-m[1] for m in m_if],
        [R * _shear(p1, k), R * _shear(p2, k)] + [-_shear(m, k) for m in m_if],
        [R * _normal(p1, k), R * _normal(p2, k)] + [-_normal(m, k) for m in m_if],
        [0.0, 0.0] + [w[0] for w in m_wall],
        [0.0, 0.0] + [w[1] + k * k * w[0] for w in m_wall],
    ]
    b = [0.0, 0.0, 4.0 * k * (R - 1.0), 0.0, 0.0, 0.0]
    x = _solve(a, b)
    return -k * (x[0] * p1[0] + x[1] * p2[0])


# --------------------------------------------------------------------------
# self test
# --------------------------------------------------------------------------

def self_test(verbose=True):
    """Run the checks and return True if all of them pass."""
    failures = []

    def check(name, ok, detail):
        if verbose:
            print("%-4s %s: %s" % ("ok" if ok else "FAIL", name, detail))
        if not ok:
            failures.append(name)

    khs = [0.001, 0.01, 0.05, 0.1, 0.3, 0.5, 1.0, 2.0, 5.0, 10.0]
    ds = [math.inf, 0.1, 0.5, 1.0, 3.0, 10.0]

    # 1. no viscosity contrast, no perturbation flow
    worst = max(abs(thick_plate_growth_rate(k, 1.0, d)) for k in khs for d in ds)
    check("R = 1 gives q = 0", worst == 0.0, "max |q| = %.1e" % worst)

    # 2. closed form for the unbounded matrix
    worst = 0.0
    for R in (0.01, 0.5, 1.5, 10.0, 100.0, 1e3, 1e4, 1e6):
        for k in khs:
            q1 = thick_plate_growth_rate(k, R)
            q2 = infinite_matrix_growth_rate(k, R)
            worst = max(worst, abs(q1 / q2 - 1))
    check("linear solve = closed form (d = inf), kh <= 10", worst < 1e-11,
          "max relative difference %.1e" % worst)
    # Beyond kh ~ 10 (lambda < 0.6 h) q ~ e^{-kh} is the small remainder of
    # order-one terms, and the solve keeps only its absolute accuracy.
    worst = max(abs(thick_plate_growth_rate(k, R) - infinite_matrix_growth_rate(k, R))
                for k in (20.0, 30.0, 50.0) for R in (0.5, 10.0, 1e4))
    check("linear solve = closed form (d = inf), kh = 20..50, absolute", worst < 1e-13,
          "max |difference| %.1e" % worst)

    # 3. wall-adapted basis against six unknowns with explicit wall conditions
    worst = 0.0
    for R in (1.5, 10.0, 100.0, 1e4):
        for k in (0.05, 0.2, 0.5, 1.0, 3.0):
            for d in (0.5, 2.0, 5.0, 20.0):
                if k * d > 30:
                    continue
                q1 = thick_plate_growth_rate(k, R, d)
                q2 = _growth_rate_six_unknowns(k, R, d)
                worst = max(worst, abs(q1 / q2 - 1))
    check("wall basis = six-unknown solve", worst < 1e-8,
          "max relative difference %.1e" % worst)

    # 4. numpy and the fallback elimination agree
    if _np is not None:
        worst = max(abs(thick_plate_growth_rate(k, R, d) /
                        thick_plate_growth_rate(k, R, d, _use_numpy=False) - 1)
                    for k in khs for R in (10.0, 1e3) for d in ds)
        check("numpy = fallback solver", worst < 1e-12,
              "max relative difference %.1e" % worst)

    # 5. thin-plate limit: R = 1e4, small kh
    worst = 0.0
    for i in range(26):
        k = 0.05 + 0.01 * i
        worst = max(worst, abs(thick_plate_growth_rate(k, 1e4) /
                               thin_plate_growth_rate(k, 1e4) - 1))
    check("thick -> thin plate (R = 1e4, kh = 0.05..0.3)", worst < 0.01,
          "max relative difference %.2e" % worst)

    # 6. walls far away: d -> inf
    ok, detail = True, []
    for R in (10.0, 1e3):
        for k in (0.1, 0.5, 2.0):
            qinf = thick_plate_growth_rate(k, R)
            errs = [abs(thick_plate_growth_rate(k, R, d) / qinf - 1)
                    for d in (1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1e4)]
            mono = all(e2 <= e1 for e1, e2 in zip(errs, errs[1:]))
            far = thick_plate_growth_rate(k, R, 1e4 / k) == qinf
            ok = ok and mono and errs[-1] < 1e-12 and far
            detail.append("%.0e" % errs[2])
    check("q(d) -> q(inf) monotonically", ok,
          "relative difference at d/h = 10: " + ", ".join(detail))

    # 7. walls close to the layer stop the fold: q -> 0 like d as d -> 0.
    # (q(d) is not monotonic for short waves: for kh ~ 2 and kd ~ 1 it exceeds
    # q(inf) by up to a few per cent.)
    ok, worst = True, 0.0
    for k in (0.1, 0.5, 2.0):
        for R in (10.0, 1e3):
            q1, q2 = (thick_plate_growth_rate(k, R, d) for d in (1e-4, 2e-4))
            worst = max(worst, q1 / thick_plate_growth_rate(k, R))
            ok = ok and abs(q2 / q1 - 2) < 1e-2
    check("q -> 0 linearly in d as d -> 0", ok and worst < 1e-2,
          "max q(d = 1e-4 h) / q(inf) = %.1e" % worst)

    # 8. sign
    lo = min(thick_plate_growth_rate(k, R, d)
             for k in khs for R in (1.01, 2.0, 10.0, 100.0, 1e4) for d in ds)
    hi = max(thick_plate_growth_rate(k, R, d)
             for k in khs for R in (0.01, 0.5, 0.99) for d in ds)
    check("q > 0 for R > 1, q < 0 for R < 1", lo > 0 and hi < 0,
          "min q (R > 1) = %.2e, max q (R < 1) = %.2e" % (lo, hi))

    # 9. dominant wavelengths
    worst = max(abs(dominant_wavelength(R, theory="thin") /
                    (2 * math.pi * (R / 6.0) ** (1.0 / 3.0)) - 1)
                for R in (10.0, 100.0, 1000.0))
    check("thin dominant wavelength = 2 pi (R/6)^(1/3)", worst < 1e-6,
          "max relative error %.1e" % worst)
    ratio = dominant_wavelength(1e6) / dominant_wavelength(1e6, theory="thin")
    check("thick dominant -> thin for R = 1e6", abs(ratio - 1) < 0.01,
          "ratio %.5f" % ratio)

    if verbose:
        print("%d failure(s)" % len(failures))
    return not failures


# --------------------------------------------------------------------------
# table
# --------------------------------------------------------------------------

def print_table():
    lams = [3, 5, 7.5, 10, 15, 20, 30, 40, 60, 80, 100]
    print("q = (perturbation dA/dt) / (A e); walls: d = lambda/2 from each interface")
    for R in (10.0, 100.0, 1000.0):
        print()
        print("R = %g" % R)
        print("%8s %12s %14s %12s" % ("lambda/h", "thick, inf", "thick, walls", "thin"))
        for lam in lams:
            print("%8g %12.4f %14.4f %12.4f" % (
                lam, growth_rate(lam, R), growth_rate(lam, R, HALF_WAVELENGTH),
                growth_rate(lam, R, theory="thin")))
    print()
    print("dominant wavelength lambda_d / h (q_max in brackets)")
    print("%8s %20s %20s %20s" % ("R", "thick, inf", "thick, walls", "thin"))
    for R in (10.0, 100.0, 1000.0):
        cells = []
        for d, th in ((math.inf, "thick"), (HALF_WAVELENGTH, "thick"), (math.inf, "thin")):
            lam = dominant_wavelength(R, d, th)
            cells.append("%9.4f (%7.3f)" % (lam, growth_rate(lam, R, d, th)))
        print("%8g %20s %20s %20s" % (R, cells[0], cells[1], cells[2]))


def main(argv):
    if "--check" in argv[1:]:
        return 0 if self_test() else 1
    if len(argv) > 1:
        print("usage: folding_theory.py [--check]", file=sys.stderr)
        return 2
    print_table()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

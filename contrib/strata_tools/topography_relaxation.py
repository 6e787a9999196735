"""The relaxation of a cosine surface topography on a layered viscous
fluid (doc/free-surface.md): the linear (small-amplitude) solution, derived
here, against which prm/benchmarks/topography-relaxation.prm and the
Crameri et al. (2012, GJI 189, 38-54) case 1 set-up are measured.

A surface h(x, t) = h0 cos(k x) exp(-t / tau) over layers of viscosities
eta_j (bottom to top), one density rho, gravity g. In each layer the
stream function is psi = sin(k x) f(y), with
    f = A cosh(k s) + B sinh(k s) + C s cosh(k s) + D s sinh(k s),
s the height above the layer's base; u = f' sin, v = -k f cos,
sigma_xy = eta (f'' + k^2 f) sin, sigma_yy = (eta / k)(f''' - 3 k^2 f') cos.
Conditions: at the bottom no slip (f = f' = 0) or free slip (f = f'' = 0);
f, f', sigma_xy, sigma_yy continuous between layers; at the surface
sigma_xy = 0 and sigma_yy = -rho g h0 (the load of the topography);
the kinematic condition dh/dt = v gives tau = h0 / (k f(H)).

  relaxation_time(k, thicknesses, viscosities, rho, g, bottom)
  half_space_time(k, eta, rho, g)   2 eta k / (rho g), the deep limit
  fit_relaxation_time(times, amplitudes)  tau of a least-squares fit of ln h
  amplitudes(rows), measured_time(rows)   the same from a run's statistics
  CRAMERI_CASE_1, case_time(case)         the benchmark's set-up and its tau
"""

import math

import numpy as np


def _basis(k, s):
    """Rows: f, f', f'', f''' of the four basis functions at s."""
    c, sh = math.cosh(k * s), math.sinh(k * s)
    return np.array(
        [
            [c, sh, s * c, s * sh],
            [k * sh, k * c, c + k * s * sh, sh + k * s * c],
            [k * k * c, k * k * sh, 2 * k * sh + k * k * s * c, 2 * k * c + k * k * s * sh],
            [
                k**3 * sh,
                k**3 * c,
                3 * k * k * c + k**3 * s * sh,
                3 * k * k * sh + k**3 * s * c,
            ],
        ]
    )


def _traction(k, eta, rows):
    """sigma_xy and sigma_yy coefficients (without the sin/cos factor)."""
    f, f1, f2, f3 = rows
    return eta * (f2 + k * k * f), (eta / k) * (f3 - 3 * k * k * f1)


def relaxation_time(k, thicknesses, viscosities, rho, g, bottom="no slip", air=None):
    """tau of the mode of wavenumber k over the layers (bottom to top).
    With @p air = (thickness, viscosity): a layer of density 0 ("sticky
    air") above them, free slip at its top, instead of the free surface:
    the load -rho g h0 is then the jump of sigma_yy at the rock's surface,
    which moves with the flow (doc/free-surface.md, "Sticky air")."""
    if air is not None:
        return _sticky_air_time(k, list(thicknesses), list(viscosities), rho, g, bottom, air)
    n = len(thicknesses)
    size = 4 * n
    a = np.zeros((size, size))
    b = np.zeros(size)
    row = 0
    base = _basis(k, 0.0)
    if bottom == "no slip":
        a[row, 0:4], a[row + 1, 0:4] = base[0], base[1]
    elif bottom == "free slip":
        a[row, 0:4], a[row + 1, 0:4] = base[0], base[2]
    else:
        raise ValueError("bottom must be 'no slip' or 'free slip'")
    row += 2
    for j in range(n - 1):
        top = _basis(k, thicknesses[j])
        above = _basis(k, 0.0)
        lo, hi = 4 * j, 4 * (j + 1)
        # f and f' continuous
        for r in (0, 1):
            a[row, lo : lo + 4] = top[r]
            a[row, hi : hi + 4] = -above[r]
            row += 1
        sxy_l, syy_l = _traction(k, viscosities[j], top)
        sxy_u, syy_u = _traction(k, viscosities[j + 1], above)
        a[row, lo : lo + 4], a[row, hi : hi + 4] = sxy_l, -sxy_u
        row += 1
        a[row, lo : lo + 4], a[row, hi : hi + 4] = syy_l, -syy_u
        row += 1
    top = _basis(k, thicknesses[-1])
    sxy, syy = _traction(k, viscosities[-1], top)
    lo = 4 * (n - 1)
    a[row, lo : lo + 4] = sxy
    row += 1
    a[row, lo : lo + 4] = syy
    b[row] = -rho * g  # h0 = 1
    coefficients = np.linalg.solve(a, b)
    f_top = top[0] @ coefficients[lo : lo + 4]
    return 1.0 / (k * f_top)


def _sticky_air_time(k, thicknesses, viscosities, rho, g, bottom, air):
    thicknesses = thicknesses + [air[0]]
    viscosities = viscosities + [air[1]]
    n = len(thicknesses)
    size = 4 * n
    a = np.zeros((size, size))
    b = np.zeros(size)
    base = _basis(k, 0.0)
    a[0, 0:4] = base[0]
    a[1, 0:4] = base[1] if bottom == "no slip" else base[2]
    row = 2
    for j in range(n - 1):
        top = _basis(k, thicknesses[j])
        above = _basis(k, 0.0)
        lo, hi = 4 * j, 4 * (j + 1)
        for r in (0, 1):
            a[row, lo : lo + 4] = top[r]
            a[row, hi : hi + 4] = -above[r]
            row += 1
        sxy_l, syy_l = _traction(k, viscosities[j], top)
        sxy_u, syy_u = _traction(k, viscosities[j + 1], above)
        a[row, lo : lo + 4], a[row, hi : hi + 4] = sxy_l, -sxy_u
        row += 1
        a[row, lo : lo + 4], a[row, hi : hi + 4] = syy_l, -syy_u
        if j == n - 2:
            b[row] = -rho * g  # the rock's surface, h0 = 1
        row += 1
    # Free slip at the top of the air: v = 0, sigma_xy = 0.
    top = _basis(k, thicknesses[-1])
    lo = 4 * (n - 1)
    a[row, lo : lo + 4] = top[0]
    a[row + 1, lo : lo + 4] = top[2]
    coefficients = np.linalg.solve(a, b)
    surface = _basis(k, thicknesses[-2])[0] @ coefficients[4 * (n - 2) : 4 * (n - 1)]
    return 1.0 / (k * surface)


def half_space_time(k, eta, rho, g):
    """The relaxation time of a uniform half-space, 2 eta k / (rho g)."""
    return 2 * eta * k / (rho * g)


def fit_relaxation_time(times, amplitudes):
    """tau from the least-squares line through (t, ln h)."""
    t = np.asarray(times, dtype=float)
    y = np.log(np.asarray(amplitudes, dtype=float))
    slope = np.polyfit(t, y, 1)[0]
    return -1.0 / slope


# Crameri et al. (2012), case 1 (prm/benchmarks/topography-relaxation.prm).
CRAMERI_CASE_1 = {
    "wavelength": 2.8e6,
    "thicknesses": [6e5, 1e5],
    "viscosities": [1e21, 1e23],
    "rho": 3300.0,
    "g": 10.0,
    "bottom": "no slip",
    "top": 7e5,
    "h0": 7000.0,
}


def case_time(case):
    """The linear relaxation time of a case (a dict like CRAMERI_CASE_1)."""
    k = 2 * math.pi / case["wavelength"]
    return relaxation_time(k, case["thicknesses"], case["viscosities"], case["rho"], case["g"],
                           case["bottom"])


def amplitudes(rows):
    """The cosine's amplitude at each step of a run: half the difference of
    the surface's highest and lowest points. The finite amplitude excites
    the second harmonic (of order k h0^2 / 2, 55 m in case 1), which raises
    crest and trough alike and so cancels, as does any change of the mean
    level."""
    return [(float(r["surface_max"]) - float(r["surface_min"])) / 2 for r in rows]


def measured_time(rows, e_foldings=3.0):
    """tau of a run's statistics rows: the fit of ln(amplitude) over the
    steps of its first @p e_foldings e-foldings (amplitude at least
    exp(-e_foldings) of the first). Later, whatever the higher harmonics
    hold shows: with a stiff lid they decay far more slowly (case 1: 22.8,
    74 and 195 kyr for 2, 3 and 4 times the wavenumber, against 14.8), and
    the second and third harmonics of the finite amplitude and of the
    piecewise linear surface then bend the curve (measured on 25 km cells:
    tau 0.08% off over 50 kyr, 1.4% over 50 to 100 kyr)."""
    t = [float(r["time"]) for r in rows]
    a = amplitudes(rows)
    keep = [i for i in range(len(a)) if a[i] >= a[0] * math.exp(-e_foldings)]
    return fit_relaxation_time([t[i] for i in keep], [a[i] for i in keep])

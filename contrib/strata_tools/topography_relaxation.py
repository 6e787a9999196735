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
  plate_deflection(k, plate, mu, depth, rho, g, q0)  an elastic plate's
                                          flexure under a cosine load, and
  thin_plate_deflection(...)              its thin-plate limit

The flexure of an incompressible elastic plate (shear modulus mu,
thickness plate) over a fluid of the same density, loaded by the pressure
q0 cos(k x), once the fluid has relaxed: by the correspondence principle
the elastic plate obeys the Stokes equations with mu for the viscosity and
the displacement for the velocity, and the relaxed fluid is a layer of
vanishing viscosity, 1e-10 (k plate)^3 mu (against the plate's bending
stiffness; the deflection changes by 4e-8 from 1e-8 on). With
tau_e = relaxation_time(k, [depth - plate, plate], [that, mu], rho, g) the
surface's displacement per unit load is
1 / (rho g tau_e), so the deflection w under the load q0 + rho g w is
w = q0 / (rho g (1 + tau_e)); for k plate << 1, tau_e -> D k^4 / (rho g)
with D = mu plate^3 / 3 (E = 3 mu, nu = 1/2) and w -> q0 / (rho g + D k^4).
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


def _layers(k, thicknesses, viscosities, bottom):
    """The system of the layers (bottom to top) but for its last two rows:
    the bottom condition and, between layers, f and f' and both tractions
    continuous. Returns the matrix, the right-hand side and the first row
    left for the top conditions."""
    n = len(thicknesses)
    a = np.zeros((4 * n, 4 * n))
    b = np.zeros(4 * n)
    base = _basis(k, 0.0)
    if bottom == "no slip":
        a[0, 0:4], a[1, 0:4] = base[0], base[1]
    elif bottom == "free slip":
        a[0, 0:4], a[1, 0:4] = base[0], base[2]
    else:
        raise ValueError("bottom must be 'no slip' or 'free slip'")
    row = 2
    for j in range(n - 1):
        top = _basis(k, thicknesses[j])
        lo, hi = 4 * j, 4 * (j + 1)
        for r in (0, 1):
            a[row, lo : lo + 4], a[row, hi : hi + 4] = top[r], -base[r]
            row += 1
        below = _traction(k, viscosities[j], top)
        above = _traction(k, viscosities[j + 1], base)
        for r in (0, 1):
            a[row, lo : lo + 4], a[row, hi : hi + 4] = below[r], -above[r]
            row += 1
    return a, b, row


def relaxation_time(k, thicknesses, viscosities, rho, g, bottom="no slip", air=None):
    """tau of the mode of wavenumber k over the layers (bottom to top).
    With @p air = (thickness, viscosity): a layer of density 0 ("sticky
    air") above them, free slip at its top, instead of the free surface:
    the load -rho g h0 is then the jump of sigma_yy at the rock's surface,
    which moves with the flow (doc/free-surface.md, "Sticky air")."""
    if air is not None:
        thicknesses = list(thicknesses) + [air[0]]
        viscosities = list(viscosities) + [air[1]]
    a, b, row = _layers(k, thicknesses, viscosities, bottom)
    n = len(thicknesses)
    top = _basis(k, thicknesses[-1])
    lo = 4 * (n - 1)
    if air is None:
        # The free surface: no shear, the load of the topography (h0 = 1).
        a[row, lo : lo + 4], a[row + 1, lo : lo + 4] = _traction(k, viscosities[-1], top)
        b[row + 1] = -rho * g
        surface, coefficients = top, slice(lo, lo + 4)
    else:
        # The load at the rock's surface, the last interface's sigma_yy
        # row; free slip at the top of the air (v = 0, sigma_xy = 0).
        b[row - 1] = -rho * g
        a[row, lo : lo + 4], a[row + 1, lo : lo + 4] = top[0], top[2]
        surface, coefficients = _basis(k, thicknesses[-2]), slice(lo - 4, lo)
    x = np.linalg.solve(a, b)
    return 1.0 / (k * (surface[0] @ x[coefficients]))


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


def plate_deflection(k, plate, mu, depth, rho, g, q0, bottom="no slip", fluid=1e-10):
    """The amplitude of the deflection of an elastic plate of thickness
    @p plate and shear modulus @p mu at the top of a fluid layer (total
    depth @p depth) of density @p rho under the load q0 cos(k x), at rest;
    the fluid's viscosity in the correspondence is @p fluid (k plate)^3 mu."""
    eta = fluid * (k * plate) ** 3 * mu
    tau = relaxation_time(k, [depth - plate, plate], [eta, mu], rho, g, bottom)
    return q0 / (rho * g * (1 + tau))


def thin_plate_deflection(k, plate, mu, rho, g, q0):
    """Its thin-plate limit q0 / (rho g + D k^4), D = mu plate^3 / 3."""
    return q0 / (rho * g + mu * plate ** 3 / 3 * k ** 4)

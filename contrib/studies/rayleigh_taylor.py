"""The isoviscous Rayleigh-Taylor instability of van Keken et al. (1997)
(prm/rayleigh-taylor.prm) to t = 250: element, uniform against adaptive
meshes (the material interface refined, every 5 steps), and the particles'
velocity in time. The error is the larger relative error of the first
maximum of vrms and of its time against the published reference (3.0916e-3
at t = 208.99; contrib/strata_tools/rayleigh_taylor.py). Results in
doc/studies/rayleigh-taylor/."""

import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

_UNIFORM = ('(s["Adaptivity/Interval"] == 0 and s["Adaptivity/Minimum refinement level"] =='
            ' s["Geometry/Global refinement"] == s["Adaptivity/Maximum refinement level"])')
_ADAPTIVE = ('(s["Adaptivity/Interval"] == 5 and s["Adaptivity/Minimum refinement level"] =='
             ' s["Geometry/Global refinement"] < s["Adaptivity/Maximum refinement level"])')
# Q2 has four times the velocity unknowns of Q1 per cell: one level lower.
_LEVELS = ('((s["Discretization/Stokes element"] == "Q1-P0" and s["Geometry/Global refinement"] >= 5)'
           ' or (s["Discretization/Stokes element"] == "Q2-P1disc" and'
           ' s["Adaptivity/Maximum refinement level"] <= 6))')

ARGUMENTS = [
    "--prm", os.path.join(ROOT, "prm", "rayleigh-taylor.prm"),
    "--work", os.path.join(ROOT, "output", "studies", "rayleigh-taylor"),
    "--out", os.path.join(ROOT, "doc", "studies", "rayleigh-taylor"),
    "--title", "Rayleigh-Taylor (van Keken et al. 1997), first maximum of vrms",
    "--set", "Time/End time=250",
    "--sweep", "Discretization/Stokes element=Q1-P0,Q2-P1disc",
    "--sweep", "Geometry/Global refinement=4,5,6,7",
    "--sweep", "Adaptivity/Interval=0,5",
    "--sweep", "Adaptivity/Minimum refinement level=4,5,6,7",
    "--sweep", "Adaptivity/Maximum refinement level=4,5,6,7",
    "--sweep", "Particles/Advection velocity=start of step,extrapolated",
    "--where", "(%s or %s) and %s" % (_UNIFORM, _ADAPTIVE, _LEVELS),
    "--import", "strata_tools.rayleigh_taylor",
    "--error", "rayleigh_taylor.error(rows)",
    "--error-label", "max relative error of the first vrms maximum and its time",
    "--colour", "Particles/Advection velocity", "--marker", "Discretization/Stokes element",
    "--target", "0.01", "--plot",
]

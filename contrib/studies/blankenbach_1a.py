"""Blankenbach et al. (1989) case 1a to steady state (prm/blankenbach-1a.prm):
element, refinement and Courant number. The error is the larger relative
error of Nu and Vrms against the benchmark values (4.884409, 42.864947).
Results in doc/studies/blankenbach-1a/."""

import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

ARGUMENTS = [
    "--prm", os.path.join(ROOT, "prm", "blankenbach-1a.prm"),
    "--work", os.path.join(ROOT, "output", "studies", "blankenbach-1a"),
    "--out", os.path.join(ROOT, "doc", "studies", "blankenbach-1a"),
    "--title", "Blankenbach 1a at steady state",
    "--set", "Time/End time=2", "--set", "Time/Steady state tolerance=1e-5",
    # As in doc/studies/blankenbach-1a/: one Stokes solve per step (the
    # shipped scene iterates the coupling of flow and temperature).
    "--set", "Temperature/Coupling iterations=1",
    "--sweep", "Discretization/Stokes element=Q1-P0,Q2-P1disc",
    "--sweep", "Geometry/Global refinement=3,4,5,6",
    "--sweep", "Time/Courant number=1,2,4,8",
    "--where", 'not (s["Discretization/Stokes element"] == "Q2-P1disc" and'
               ' s["Geometry/Global refinement"] == 6)',
    "--error", "max(abs(last['nusselt'] / 4.884409 - 1), abs(last['vrms'] / 42.864947 - 1))",
    "--error-label", "max relative error of Nu and Vrms",
    "--colour", "Discretization/Stokes element", "--marker", "Time/Courant number",
    "--target", "0.01", "--plot",
]

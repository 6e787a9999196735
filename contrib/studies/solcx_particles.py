"""SolCx with the viscosity from particles (prm/benchmarks/solcx.prm, jump
1e6 at x = 1/3, inside cells at every refinement; random particles):
element, refinement, particles per cell and viscosity averaging. The error
is the relative velocity L2 error (vrms is the velocity's L2 norm on the
unit square). Results in doc/studies/solcx-particles/."""

import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

ARGUMENTS = [
    "--prm", os.path.join(ROOT, "prm", "benchmarks", "solcx.prm"),
    "--work", os.path.join(ROOT, "output", "studies", "solcx-particles"),
    "--out", os.path.join(ROOT, "doc", "studies", "solcx-particles"),
    "--title", "SolCx (1e6 jump inside cells), viscosity from particles",
    "--set", "Benchmark/SolCx/Jump position=0.3333333333333333",
    "--set", "Particles/Initial layout=random",
    "--sweep", "Discretization/Stokes element=Q1-P0,Q2-P1disc",
    "--sweep", "Geometry/Global refinement=3,4,5,6,7",
    "--sweep", "Particles/Particles per cell=4,16,36",
    "--sweep", "Materials/Viscosity averaging=none,arithmetic,harmonic",
    # Q2's automatic (bicubic) weights need 16 particles; Q2 on 128^2 costs
    # more than the Q1 runs it would be compared with.
    "--where", '(s["Discretization/Stokes element"] == "Q1-P0" and s["Geometry/Global refinement"] >= 4)'
               ' or (s["Discretization/Stokes element"] == "Q2-P1disc" and'
               ' s["Particles/Particles per cell"] >= 16 and s["Geometry/Global refinement"] <= 6)',
    "--error", "last['u_L2'] / last['vrms']",
    "--error-label", "relative velocity L2 error",
    "--colour", "Materials/Viscosity averaging", "--marker", "Discretization/Stokes element",
    "--target", "0.01", "--plot",
]

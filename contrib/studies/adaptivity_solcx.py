"""SolCx with the viscosity jump (1 to 1e6) inside cells (x = 1/3; Q2-P1disc,
harmonic averaging, 16 random particles per cell; prm/benchmarks/solcx.prm):
uniform meshes against meshes refined along the jump by initial adaptations
(the material interface of the initial layout) before the particles are
generated. The error is the relative velocity L2 error. Results in
doc/studies/adaptivity-solcx/ (doc/adaptivity.md)."""

import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

_LEVEL = 's["Geometry/Global refinement"]'
_MAX = 's["Adaptivity/Maximum refinement level"]'
_STEPS = 's["Adaptivity/Initial adaptation steps"]'

ARGUMENTS = [
    "--prm", os.path.join(ROOT, "prm", "benchmarks", "solcx.prm"),
    "--work", os.path.join(ROOT, "output", "studies", "adaptivity-solcx"),
    "--out", os.path.join(ROOT, "doc", "studies", "adaptivity-solcx"),
    "--title", "SolCx (1e6 jump inside cells): uniform against adaptive meshes",
    "--set", "Benchmark/SolCx/Jump position=0.3333333333333333",
    "--set", "Materials/Viscosity averaging=harmonic",
    "--set", "Particles/Particles per cell=16", "--set", "Particles/Initial layout=random",
    # Written out, so that the uniform runs' level options are allowed (a
    # warning: they have no effect there).
    "--set", "Adaptivity/Interval=0",
    "--sweep", "Geometry/Global refinement=4,5,6,7,8",
    "--sweep", "Adaptivity/Initial adaptation steps=0,1,2,3",
    "--sweep", "Adaptivity/Maximum refinement level=4,5,6,7,8",
    # Uniform: no adaptation, the maximum level the mesh's own. Adaptive:
    # from the level given, that many initial adaptations up to the maximum.
    "--sweep", "Adaptivity/Minimum refinement level=4,5,6,7,8",
    "--where", "s['Adaptivity/Minimum refinement level'] == %s and ((%s == 0 and %s == %s) or "
               "(%s > 0 and %s == %s + %s and %s >= 5))" % (_LEVEL, _STEPS, _MAX, _LEVEL, _STEPS, _MAX,
                                                           _LEVEL, _STEPS, _MAX),
    "--error", "last['u_L2'] / last['vrms']",
    "--error-label", "relative velocity L2 error",
    "--colour", "Adaptivity/Initial adaptation steps", "--marker", "Adaptivity/Maximum refinement level",
    "--target", "0.003", "--plot",
]

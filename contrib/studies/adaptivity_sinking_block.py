"""The sinking block (prm/sinking-block.prm, Q2-P1disc, 16 particles per
cell) to t = 1000: uniform meshes against adaptive ones that refine the
block's faces (material interface) to the maximum level from a base three
levels coarser, adapting every 5 steps after three initial adaptations. The
error is the block's mean height at t = 1000 against that of the uniform
128^2 mesh, 0.509751 (doc/adaptivity.md, "Measured: the sinking block";
the finest uniform run here). Results in doc/studies/adaptivity-sinking-block/."""

import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

REFERENCE_HEIGHT = 0.509751

_LEVEL = 's["Geometry/Global refinement"]'
_MAX = 's["Adaptivity/Maximum refinement level"]'
_INTERVAL = 's["Adaptivity/Interval"]'

ARGUMENTS = [
    "--prm", os.path.join(ROOT, "prm", "sinking-block.prm"),
    "--work", os.path.join(ROOT, "output", "studies", "adaptivity-sinking-block"),
    "--out", os.path.join(ROOT, "doc", "studies", "adaptivity-sinking-block"),
    "--title", "Sinking block at t = 1000: uniform against adaptive meshes",
    "--set", "Time/End time=1000", "--set", "Geometry/Cells per direction=1, 1",
    "--sweep", "Geometry/Global refinement=2,3,4,5,6,7",
    "--sweep", "Adaptivity/Interval=0,5",
    "--sweep", "Adaptivity/Initial adaptation steps=0,3",
    "--sweep", "Adaptivity/Minimum refinement level=2,3,4,5,6,7",
    "--sweep", "Adaptivity/Maximum refinement level=5,6,7",
    "--where", "s['Adaptivity/Minimum refinement level'] == %s and ((%s == 0 and "
               "s['Adaptivity/Initial adaptation steps'] == 0 and %s == %s) or (%s == 5 and "
               "s['Adaptivity/Initial adaptation steps'] == 3 and %s == %s + 3))"
               % (_LEVEL, _INTERVAL, _MAX, _LEVEL, _INTERVAL, _MAX, _LEVEL),
    "--error", "abs(last['block_mean_height'] - %r)" % REFERENCE_HEIGHT,
    "--error-label", "|block mean height - uniform 128^2's| at t = 1000",
    "--colour", "Adaptivity/Interval", "--marker", "Adaptivity/Maximum refinement level",
    "--target", "0.001", "--plot",
]

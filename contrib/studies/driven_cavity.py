"""The paper's driven cavity over time (prm/driven-cavity.prm, to t = 5):
cells, particles per cell, weights and Courant number. The error is Err of
eq. (16) against a Gauss-point solution on 320 x 320 cells, averaged over
the run (t > 0); 'Particles per cell = 0' is the Gauss-point run on the
study's own mesh (the mesh's part of the error). The meshes have 20, 40
and 80 cells per side so that the ends of the driven segment (x = 0.4,
0.6) are nodes of every mesh: on 24 and 48 cells they are not, the
segment's interpolated width differs from mesh to mesh, and the mesh error
does not decrease monotonically (doc/studies/README.md). Results in
doc/studies/driven-cavity/."""

import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OUT = os.path.join(ROOT, "doc", "studies", "driven-cavity")
REFERENCE = os.path.join(ROOT, "output", "studies", "driven-cavity-reference")

# Gauss points: one run per mesh (weights and Courant number do not change
# a steady isoviscous flow on a fixed mesh). The Courant number changed no
# error by more than 3% on 24 and 48 cells, so the finest mesh runs at 1.
WHERE = ('(s["Particles/Particles per cell"] > 0 or (s["Particles/Weights"] == "fixed"'
         ' and s["Time/Courant number"] == 1)) and'
         ' (s["Geometry/Cells per direction"] < 80 or s["Time/Courant number"] == 1)')

ARGUMENTS = [
    "--prm", os.path.join(ROOT, "prm", "driven-cavity.prm"),
    "--work", os.path.join(ROOT, "output", "studies", "driven-cavity"),
    "--out", OUT,
    "--title", "Driven cavity: Err (eq. 16) averaged over 0 < t <= 5",
    "--set", "Time/Maximum number of steps=0", "--set", "Time/End time=5",
    "--set", "Postprocess/Reference nodal velocity=" + os.path.join(REFERENCE, "nodal_velocity.csv"),
    "--sweep", "Geometry/Cells per direction=20,40,80",
    "--sweep", "Particles/Particles per cell=0,4,16",
    "--sweep", "Particles/Weights=fixed,linear",
    "--sweep", "Time/Courant number=0.5,1",
    "--where", WHERE,
    "--error", "sum(col('velocity_error')[1:]) / len(col('velocity_error')[1:])",
    "--error-label", "Err (eq. 16), mean over the run",
    "--colour", "Particles/Weights", "--marker", "Particles/Particles per cell",
    "--target", "0.05", "--plot",
]


def prepare(a):
    """The reference: Gauss points on 320 x 320 cells, first step only."""
    if os.path.exists(os.path.join(REFERENCE, "nodal_velocity.csv")):
        return
    from strata_tools import run  # contrib/ is on the path of contrib/study.py
    run.run(a.strata, a.prm, a.np, a.mpiexec,
            ["Geometry/Cells per direction=320", "Particles/Particles per cell=0",
             "Time/Maximum number of steps=0", "Time/End time=0",
             "Postprocess/Write nodal velocity=true", "Output/Write fields=false",
             "Output directory=" + REFERENCE])

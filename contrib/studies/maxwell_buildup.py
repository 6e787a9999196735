"""Maxwell stress build-up (prm/maxwell-buildup.prm): the elastic time step
dte and the advection step dt, for both stress updates. Results in
doc/studies/maxwell-buildup/ (doc/studies/README.md)."""

import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STEPS = "1,0.5,0.2,0.1,0.05,0.02,0.01"

ARGUMENTS = [
    "--prm", os.path.join(ROOT, "prm", "maxwell-buildup.prm"),
    "--work", os.path.join(ROOT, "output", "studies", "maxwell-buildup"),
    "--out", os.path.join(ROOT, "doc", "studies", "maxwell-buildup"),
    "--title", "Maxwell build-up: largest error of tau_xx over 0 < t <= 5 alpha",
    "--sweep", "Materials/Stress update=paper,exponential",
    "--sweep", "Materials/Elastic time step=" + STEPS,
    "--sweep", "Time/Fixed time step=" + STEPS,
    # dt <= dte is enforced by Strata (the step never exceeds dte).
    "--where", 's["Time/Fixed time step"] <= s["Materials/Elastic time step"]',
    "--import", "maxwell_error", "--error", "maxwell_error.buildup(rows)",
    "--error-label", "max |tau_xx / exact - 1| over the curve",
    "--colour", "Materials/Stress update", "--marker", "Materials/Elastic time step",
    "--target", "0.01", "--plot",
]

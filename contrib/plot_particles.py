#!/usr/bin/env python3
"""Plot the particles of one output step, coloured by a property.

  /usr/bin/python3 contrib/plot_particles.py OUTPUT_DIR [--step N] [--property material]
                   [--png FILE]

Reads OUTPUT_DIR/fields/particles_NNNNN.pvtu with VTK's reader (python3-vtk9)
and draws a 2D scatter plot with matplotlib."""

import argparse
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from strata_tools import vtu  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("output")
    ap.add_argument("--step", type=int, help="default: the last one")
    ap.add_argument("--property", default="material")
    ap.add_argument("--png")
    ap.add_argument("--title", default="")
    ap.add_argument("--size", type=float, default=0.3, help="marker size")
    a = ap.parse_args()
    steps = vtu.outputs(a.output, "particles")
    if a.step is not None:
        steps = {s: f for s, f in steps.items() if s == a.step}
    if not steps:
        raise SystemExit("no particle output found in %s/fields" % a.output)
    file = steps[max(steps)]
    points, fields = vtu.read(file)
    fig, ax = plt.subplots(figsize=(6, 6))
    sc = ax.scatter(points[:, 0], points[:, 1], c=fields[a.property], s=a.size,
                    cmap="coolwarm", linewidths=0)
    ax.set_aspect("equal")
    ax.set_title(a.title or "%s, %s" % (os.path.basename(file), a.property))
    fig.colorbar(sc, ax=ax, shrink=0.7, label=a.property)
    out = a.png or os.path.join(a.output, "particles.png")
    fig.savefig(out, dpi=120, bbox_inches="tight")
    print("wrote", out)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Plot the particles of one output step, coloured by a property.

  /usr/bin/python3 contrib/plot_particles.py OUTPUT_DIR [--step N] [--property material]
                   [--png FILE]

Reads OUTPUT_DIR/fields/particles_NNNNN.pvtu with VTK's reader (python3-vtk9)
and draws a 2D scatter plot with matplotlib."""

import argparse
import glob
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import vtk  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402


def read(pvtu):
    reader = vtk.vtkXMLPUnstructuredGridReader()
    reader.SetFileName(pvtu)
    reader.Update()
    grid = reader.GetOutput()
    points = vtk_to_numpy(grid.GetPoints().GetData())
    data = grid.GetPointData()
    fields = {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i))
              for i in range(data.GetNumberOfArrays())}
    return points, fields


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("output")
    ap.add_argument("--step", type=int, help="default: the last one")
    ap.add_argument("--property", default="material")
    ap.add_argument("--png")
    ap.add_argument("--title", default="")
    ap.add_argument("--size", type=float, default=0.3, help="marker size")
    a = ap.parse_args()
    files = sorted(glob.glob(os.path.join(a.output, "fields", "particles_*.pvtu")))
    if a.step is not None:
        files = [f for f in files if f.endswith("_%05d.pvtu" % a.step)]
    if not files:
        raise SystemExit("no particle output found in %s/fields" % a.output)
    points, fields = read(files[-1])
    fig, ax = plt.subplots(figsize=(6, 6))
    sc = ax.scatter(points[:, 0], points[:, 1], c=fields[a.property], s=a.size,
                    cmap="coolwarm", linewidths=0)
    ax.set_aspect("equal")
    ax.set_title(a.title or "%s, %s" % (os.path.basename(files[-1]), a.property))
    fig.colorbar(sc, ax=ax, shrink=0.7, label=a.property)
    out = a.png or os.path.join(a.output, "particles.png")
    fig.savefig(out, dpi=120, bbox_inches="tight")
    print("wrote", out)


if __name__ == "__main__":
    main()

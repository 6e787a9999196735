#!/usr/bin/env python3
"""Figures of the convection with suspended crystals (prm/crystals.prm), in
the form of Moresi, Dufour & Muehlhaus (2003), Fig. 12.

  /usr/bin/python3 contrib/crystals_figures.py OUTPUT_DIR [--out doc/figures/crystals]
        [--frames 0 0.008 0.015 0.05 0.12 0.3] [--reversal 0.015]

frames.png: the temperature (grey scale) with the crystals' particles (black)
at the output steps closest to --frames; mean-height.png and
mean-height.csv: the crystals' mean height and vrms against time, with the
time of the density reversal marked."""

import argparse
import csv
import glob
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_particles  # noqa: E402


def number(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return np.nan


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("output")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "..", "doc",
                                                  "figures", "crystals"))
    ap.add_argument("--frames", type=float, nargs="+", default=[0, 0.008, 0.015, 0.05, 0.12, 0.3])
    ap.add_argument("--reversal", type=float, default=0.015)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.output, "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    t = np.array([number(r["time"]) for r in rows])
    h = np.array([number(r["crystal_mean_height"]) for r in rows])
    v = np.array([number(r["vrms"]) for r in rows])
    nu = np.array([number(r["nusselt"]) for r in rows])
    with open(os.path.join(a.out, "mean-height.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", "crystal_mean_height", "vrms", "nusselt"])
        for row in zip(t, h, v, nu):
            w.writerow(["%.6g" % x for x in row])
    fig, ax = plt.subplots(figsize=(6.5, 3.6))
    ax.plot(t, h, "k", label="crystals' mean height")
    ax.set_xlabel("time")
    ax.set_ylabel("mean height of the crystals")
    ax.axvline(a.reversal, color="red", lw=0.8, ls="--", label="density reversed")
    ax2 = ax.twinx()
    ax2.plot(t, v, color="tab:blue", lw=0.8, label="vrms")
    ax2.set_ylabel("vrms", color="tab:blue")
    ax.legend(loc="center right", fontsize=8)
    ax.set_title("Settling and overturn of the crystals (cf. Fig. 12)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "mean-height.png"), dpi=110)

    import vtk  # noqa: E402
    from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402
    step_time = {int(number(r["step"])): number(r["time"]) for r in rows}
    particles = {int(re.findall(r"(\d+)\.pvtu$", p)[0]): p
                 for p in glob.glob(os.path.join(a.output, "fields", "particles_*.pvtu"))}
    fields = {int(re.findall(r"(\d+)\.pvtu$", p)[0]): p
              for p in glob.glob(os.path.join(a.output, "fields", "solution_*.pvtu"))}
    steps = sorted(set(particles) & set(fields))
    if not steps:
        print("no field output in", a.output)
        return
    n = len(a.frames)
    fig, axes = plt.subplots(2, (n + 1) // 2, figsize=(3.2 * ((n + 1) // 2), 6.6))
    for ax, want, label in zip(axes.flat, a.frames, "abcdefghij"):
        s = min(steps, key=lambda k: abs(step_time.get(k, 1e9) - want))
        reader = vtk.vtkXMLPUnstructuredGridReader()
        reader.SetFileName(fields[s])
        reader.Update()
        grid = reader.GetOutput()
        xy = vtk_to_numpy(grid.GetPoints().GetData())
        T = vtk_to_numpy(grid.GetPointData().GetArray("temperature"))
        ax.tricontourf(xy[:, 0], xy[:, 1], T, levels=20, cmap="Greys_r", vmin=-0.3, vmax=1.2)
        x, f = plot_particles.read(particles[s])
        c = f["material"] > 0.5
        ax.scatter(x[c, 0], x[c, 1], s=0.4, c="k", linewidths=0)
        ax.set_aspect("equal")
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title("(%s) t = %.3f" % (label, step_time[s]), fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "frames.png"), dpi=120)
    print("wrote", a.out)


if __name__ == "__main__":
    main()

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
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from strata_tools import ROOT, statistics, vtu  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("output")
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "figures", "crystals"))
    ap.add_argument("--frames", type=float, nargs="+", default=[0, 0.008, 0.015, 0.05, 0.12, 0.3])
    ap.add_argument("--reversal", type=float, default=0.015)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = statistics.read(a.output)
    names = ("time", "crystal_mean_height", "vrms", "nusselt")
    columns = {k: np.array(c) for k, c in statistics.columns(rows).items() if k in names}
    t, h, v, nu = (columns[k] for k in names)
    statistics.write_csv(os.path.join(a.out, "mean-height.csv"),
                         [{k: "%.6g" % columns[k][i] for k in names} for i in range(len(rows))],
                         names)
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

    step_time = {s: r["time"] for s, r in statistics.by_step(rows).items()}
    particles = vtu.outputs(a.output, "particles")
    fields = vtu.outputs(a.output, "solution")
    steps = sorted(set(particles) & set(fields))
    if not steps:
        print("no field output in", a.output)
        return
    n = len(a.frames)
    fig, axes = plt.subplots(2, (n + 1) // 2, figsize=(3.2 * ((n + 1) // 2), 6.6))
    for ax, want, label in zip(axes.flat, a.frames, "abcdefghij"):
        s = min(steps, key=lambda k: abs(step_time.get(k, 1e9) - want))
        xy, data = vtu.read(fields[s])
        T = data["temperature"]
        ax.tricontourf(xy[:, 0], xy[:, 1], T, levels=20, cmap="Greys_r", vmin=-0.3, vmax=1.2)
        x, f = vtu.read(particles[s])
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

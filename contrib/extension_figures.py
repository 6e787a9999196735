#!/usr/bin/env python3
"""Figures of the extension-with-yield experiment (prm/extension.prm) in the
form of Moresi, Dufour & Muehlhaus (2003), Figs. 9 and 10.

  /usr/bin/python3 contrib/extension_figures.py OUTPUT_DIR [--out doc/figures/extension]
        [--frames 0.08 0.1 0.12 ...]

From OUTPUT_DIR/tracers.csv: stress.png (second stress invariant at the
tracers a, b, c against time, with the yield stress and the elastic
prediction) and displacement.png (their horizontal displacement), and
tracers.csv copied next to them. From the particle output
(OUTPUT_DIR/fields/particles_*.pvtu): frames.png, the layer's particles at
the times closest to --frames, black where they deform at yield (Fig. 9).
The paper's event times are marked for comparison (doc/extension.md)."""

import argparse
import os
import shutil

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from strata_tools import ROOT, analytic, statistics, vtu  # noqa: E402

PAPER_EVENTS = [(0.180, "uniform"), (0.212, "all at yield"), (0.220, "shear bands"),
                (0.227, "two necks"), (0.2359, "one neck"), (0.2404, "separation")]


def table(directory, name):
    """The columns of a table of the run as numpy arrays (NaN where a cell
    is empty or text, such as the nonlinear history)."""
    return {k: np.array(c) for k, c in statistics.columns(statistics.read(directory, name)).items()}


def plot_tracers(a, t, tr, names, column, ylabel, title, png, extra=None):
    """One curve per tracer of @p column against time, the paper's event
    times marked; @p extra(ax) adds to it."""
    fig, ax = plt.subplots(figsize=(6.5, 4))
    for n in names:
        ax.plot(t, tr[n + column], label="tracer " + n)
    if extra:
        extra(ax)
    for te, _ in PAPER_EVENTS:
        ax.axvline(te, color="red", lw=0.4, alpha=0.5)
    ax.set_xlabel("time")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, png), dpi=110)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("output")
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "figures", "extension"))
    ap.add_argument("--frames", type=float, nargs="+")
    ap.add_argument("--mu", type=float, default=1e6)
    ap.add_argument("--eta", type=float, default=1e8)
    ap.add_argument("--yield-stress", type=float, default=3e5)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    tr = table(a.output, "tracers.csv")
    t = tr["time"]
    names = [k[:-len("_stress_II")] for k in tr if k.endswith("_stress_II")]
    tau = analytic.extension_prediction(t[-1], a.mu, a.eta, 5.0, 3.0)

    def prediction_and_yield(ax):
        ax.plot(t, [min(tau(x), 1e300) for x in t], "k:", label="elastic prediction")
        ax.axhline(a.yield_stress, color="gray", lw=0.8, ls="--", label="yield stress")
        ax.set_ylim(0, 1.3 * a.yield_stress)

    plot_tracers(a, t, tr, names, "_stress_II", "second invariant of the stress",
                 "Extension with yield: stress at the sample points (cf. Fig. 10a)", "stress.png",
                 prediction_and_yield)
    plot_tracers(a, t, tr, names, "_displacement_x", "horizontal displacement",
                 "Displacement of the sample points (cf. Fig. 10b)", "displacement.png")
    shutil.copy(os.path.join(a.output, "tracers.csv"), os.path.join(a.out, "tracers.csv"))

    steps = vtu.outputs(a.output, "particles")
    if a.frames and steps:
        stats = table(a.output, "statistics.csv")
        step_time = dict(zip(stats["step"].astype(int), stats["time"]))
        fig, axes = plt.subplots(len(a.frames), 1, figsize=(7, 1.6 * len(a.frames)))
        for ax, want in zip(np.atleast_1d(axes), a.frames):
            s = min(steps, key=lambda k: abs(step_time.get(k, 1e9) - want))
            x, f = vtu.read(steps[s])
            layer = f["material"] > 0.5
            y = f.get("yielding", np.zeros(len(x)))
            ax.scatter(x[layer, 0], x[layer, 1], s=0.3, c=np.where(y[layer] > 0.5, "k", "0.75"),
                       linewidths=0)
            for n in names:
                i = int(np.argmin(abs(t - step_time[s])))
                ax.plot(tr[n + "_x"][i], tr[n + "_y"][i], "r.", ms=4)
                ax.annotate(n, (tr[n + "_x"][i], tr[n + "_y"][i] + 0.08), color="r", fontsize=7)
            ax.set_aspect("equal")
            ax.set_xlim(0, 3 + 5 * max(a.frames))
            ax.set_ylim(0, 1)
            ax.set_yticks([])
            ax.set_title("t = %.4f" % step_time[s], fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "frames.png"), dpi=130)
    print("wrote", a.out)


if __name__ == "__main__":
    main()

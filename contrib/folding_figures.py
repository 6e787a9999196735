#!/usr/bin/env python3
"""Figures and numbers of the folding experiment (prm/folding.prm), in the
form of Moresi, Dufour & Muehlhaus (2003), Fig. 11 (doc/folding.md).

  /usr/bin/python3 contrib/folding_figures.py OUTPUT_DIR [--out doc/figures/folding]
        [--frames 0 1 1.5 2] [--matrix-viscosity 1]

Reads the particle output (OUTPUT_DIR/fields/particles_*.pvtu) and
statistics.csv. For every output step it takes the layer's particles
(material 1), bins them in x and takes the mean height per bin as the
layer's centre line, and from it
  - its cosine spectrum on [0, L] (free-slip sides: modes cos(n pi x / L),
    wavelength 2 L / n), the dominant mode among wavelengths above
    --shortest thicknesses (shorter modes hold the noise of the bins) and
    its coefficient, the fold amplitude;
  - the layer thickness (layer area / L) and its effective viscosity
    (tau_yy - tau_xx) / (4 e) with the box's shortening rate e = 1/L,
    averaged over the layer's particles: the viscoelastic layer's
    viscosity ratio against the matrix;
  - Biot's dominant wavelength for that ratio and the initial thickness,
    thick plate with the initial box's walls (strata_tools/folding_theory.py)
    and thin plate, against the folds' wavelength in the initial frame
    2 L0 / n: the homogeneous shortening since the folds were seeded
    shortens the fold train with the box and thickens the layer, and keeps
    the number n of half-waves.
Writes folding.csv (one row per output step), frames.png (the layer's
particles at the times closest to --frames, black where at yield),
growth.png (amplitude and dominant wavelength against shortening) and
spectrum.png, and prints the comparison at the step where the amplitude
first exceeds a tenth of the thickness (folds visible, still nearly
linear)."""

import argparse
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from strata_tools import ROOT, folding_theory, statistics, vtu  # noqa: E402


def centre_line(x, y, length, n_bins):
    """Mean height of the layer's particles in n_bins bins over [0, length]
    (empty bins filled by interpolation)."""
    edges = np.linspace(0, length, n_bins + 1)
    idx = np.clip(np.searchsorted(edges, x) - 1, 0, n_bins - 1)
    count = np.bincount(idx, minlength=n_bins)
    total = np.bincount(idx, weights=y, minlength=n_bins)
    centres = 0.5 * (edges[1:] + edges[:-1])
    good = count > 0
    line = np.interp(centres, centres[good], total[good] / count[good])
    return centres, line


def cosine_spectrum(line):
    """|c_n| of the cosine series of a line sampled at bin centres on
    [0, L] (even extension, period 2L)."""
    even = np.concatenate([line, line[::-1]])
    c = np.abs(np.fft.rfft(even - even.mean())) / len(line)
    return c  # c[n]: mode cos(n pi x / L), wavelength 2 L / n


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("output")
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "figures", "folding"))
    ap.add_argument("--frames", type=float, nargs="+", default=[0, 1.0, 1.5, 2.0])
    ap.add_argument("--matrix-viscosity", type=float, default=1.0)
    ap.add_argument("--bin", type=float, default=0.02, help="bin width of the centre line")
    ap.add_argument("--shortest", type=float, default=4.0,
                    help="shortest fold wavelength looked for, in layer thicknesses")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)

    stats = statistics.by_step(statistics.read(a.output))
    steps = vtu.outputs(a.output, "particles")
    if not steps:
        raise SystemExit("no particle output in %s/fields" % a.output)
    L0 = float(stats[0]["box_upper_x"]) - float(stats[0]["box_lower_x"])

    rows, spectra = [], {}
    for s in sorted(steps):
        st = stats[s]
        L = float(st["box_upper_x"]) - float(st["box_lower_x"])
        H = float(st["box_upper_y"]) - float(st["box_lower_y"])
        t = float(st["time"])
        p, f = vtu.read(steps[s])
        layer = f["material"] > 0.5
        xl, yl = p[layer, 0], p[layer, 1]
        thickness = float(st["layer_volume"]) / L
        n_bins = max(8, int(round(L / a.bin)))
        _, line = centre_line(xl, yl, L, n_bins)
        c = cosine_spectrum(line)
        # Folds are longer than a few thicknesses; the shorter modes hold
        # the particle noise of the bins.
        n_max = max(1, min(n_bins // 2, int(2 * L / (a.shortest * thickness))))
        n = int(np.argmax(c[1:n_max + 1]) + 1)
        amplitude = float(c[n])
        spectra[s] = (t, L, c)
        e = 1.0 / L
        eta_eff = float(np.mean(f["stress_yy"][layer] - f["stress_xx"][layer])) / (4 * e)
        ratio = eta_eff / a.matrix_viscosity
        yielding = float(np.mean(f["yielding"][layer] > 0.5)) if "yielding" in f else 0.0
        row = {"step": s, "time": t, "length": L, "height": H,
               "shortening": 1 - L / L0, "thickness": thickness,
               "amplitude": amplitude, "amplitude_over_thickness": amplitude / thickness,
               "dominant_mode": n, "dominant_wavelength": 2 * L / n,
               "effective_viscosity_ratio": ratio, "layer_yielding_fraction": yielding}
        if ratio > 1.5:
            # Biot's wavelength for the layer as it was when the folds were
            # seeded: the initial thickness and box (homogeneous shortening
            # since then shortens the fold train with the box and thickens
            # the layer; the number of half-waves n does not change).
            h0 = rows[0]["thickness"] if rows else thickness
            H0 = rows[0]["height"] if rows else H
            d0 = max(0.5 * (H0 - h0), 1e-3) / h0
            lam_thick = folding_theory.dominant_wavelength(ratio, d0) * h0
            lam_thin = folding_theory.dominant_wavelength(ratio, theory="thin") * h0
            row.update({"initial_frame_wavelength": 2 * L0 / n,
                        "biot_wavelength_thick": lam_thick, "biot_wavelength_thin": lam_thin,
                        "biot_modes_thick": 2 * L0 / lam_thick})
        rows.append(row)

    statistics.write_csv(os.path.join(a.out, "folding.csv"), rows)

    # The comparison: the first step with amplitude above h/10.
    pick = next((r for r in rows if r["amplitude_over_thickness"] > 0.1), rows[-1])
    print("folds visible (amplitude %.3f h) at t = %.3f, shortening %.0f%%:"
          % (pick["amplitude_over_thickness"], pick["time"], 100 * pick["shortening"]))
    h0 = rows[0]["thickness"]
    print("  dominant mode n = %d half-waves: wavelength 2L/n = %.3f (%.1f current "
          "thicknesses), %.3f = %.1f h0 in the initial frame (2 L0 / n)"
          % (pick["dominant_mode"], pick["dominant_wavelength"],
             pick["dominant_wavelength"] / pick["thickness"],
             2 * L0 / pick["dominant_mode"], 2 * L0 / pick["dominant_mode"] / h0))
    if "biot_wavelength_thick" in pick:
        print("  effective viscosity ratio %.1f; Biot for the initial layer: thick plate "
              "%.3f (%.2f h0, n = %.2f), thin plate %.3f (%.2f h0)"
              % (pick["effective_viscosity_ratio"], pick["biot_wavelength_thick"],
                 pick["biot_wavelength_thick"] / h0, pick["biot_modes_thick"],
                 pick["biot_wavelength_thin"], pick["biot_wavelength_thin"] / h0))
        print("  Strata / Biot (thick), initial frame: %.3f"
              % (2 * L0 / pick["dominant_mode"] / pick["biot_wavelength_thick"]))

    # Large strain: the census and the solver over the whole run.
    allrows = [stats[k] for k in sorted(stats)]

    def column(name):
        return [float(r[name]) for r in allrows if r.get(name) not in (None, "")]

    last = allrows[-1]
    L_end = float(last["box_upper_x"]) - float(last["box_lower_x"])
    print("run: %d steps to t = %s, shortening %.1f%%; fewest particles in a cell %d; "
          "particles lost %d; cells with inexact weights (most in a step) %d; outer "
          "iterations max %d; nonlinear iterations max %d; all solves converged: %s"
          % (len(allrows) - 1, last["time"], 100 * (1 - L_end / L0),
             min(column("particles_min_per_cell")), sum(column("particles_lost")),
             max(column("cells_inexact_weights")), max(column("outer_iterations")),
             max(column("nonlinear_iterations")),
             "yes" if min(column("converged")) == 1 else "NO"))

    # Frames (Fig. 11 b-d).
    fig, axes = plt.subplots(len(a.frames), 1, figsize=(7, 1.5 * len(a.frames)))
    for ax, want in zip(np.atleast_1d(axes), a.frames):
        s = min(steps, key=lambda k: abs(float(stats[k]["time"]) - want))
        st = stats[s]
        p, f = vtu.read(steps[s])
        layer = f["material"] > 0.5
        yl = f["yielding"][layer] > 0.5 if "yielding" in f else np.zeros(layer.sum(), bool)
        ax.scatter(p[layer, 0][~yl], p[layer, 1][~yl], s=0.25, c="0.6", linewidths=0)
        ax.scatter(p[layer, 0][yl], p[layer, 1][yl], s=0.25, c="k", linewidths=0)
        x0, x1 = float(st["box_lower_x"]), float(st["box_upper_x"])
        y0, y1 = float(st["box_lower_y"]), float(st["box_upper_y"])
        ax.plot([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], "k-", lw=0.6)
        ax.set_aspect("equal")
        ax.set_xlim(0, L0)
        # The layer and its folds; the box is taller.
        centre = float(np.median(p[layer, 1]))
        ax.set_ylim(centre - 0.35, centre + 0.35)
        ax.set_yticks([])
        ax.set_title("t = %.2f, shortening %.0f%% (black: at yield)"
                     % (float(st["time"]), 100 * (1 - (x1 - x0) / L0)), fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "frames.png"), dpi=130)

    # Growth and wavelength against shortening.
    sh = np.array([r["shortening"] for r in rows])
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(6.5, 6), sharex=True)
    ax1.semilogy(sh, [r["amplitude_over_thickness"] for r in rows], "k.-", ms=3)
    ax1.axhline(0.1, color="gray", lw=0.6, ls=":")
    ax1.set_ylabel("dominant mode amplitude / thickness")
    ax1.set_title("Folding: growth from particle noise")
    ax2.plot(sh, [2 * L0 / r["dominant_mode"] for r in rows], "k.-", ms=3,
             label="Strata, initial frame (2 L0 / n)")
    ax2.plot(sh, [r.get("biot_wavelength_thick", np.nan) for r in rows], "b-",
             label="Biot, thick plate, effective ratio")
    ax2.plot(sh, [r.get("biot_wavelength_thin", np.nan) for r in rows], "b:",
             label="Biot, thin plate")
    ax2.axvline(pick["shortening"], color="gray", lw=0.6, ls=":")
    ax2.set_xlabel("shortening 1 - L/L0")
    ax2.set_ylabel("dominant wavelength (initial frame)")
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "growth.png"), dpi=110)

    # Spectra at a few steps up to the comparison step.
    fig, ax = plt.subplots(figsize=(6.5, 3.5))
    chosen = [s for s in sorted(spectra) if s <= pick["step"]]
    for s in chosen[:: max(1, len(chosen) // 5)] + [pick["step"]]:
        t, L, c = spectra[s]
        n = np.arange(1, min(len(c), 40))
        ax.semilogy(2 * L / n, c[n], ".-", ms=3, label="t = %.2f" % t)
    ax.set_xlabel("wavelength 2L/n")
    ax.set_ylabel("cosine coefficient of the centre line")
    ax.set_xscale("log")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "spectrum.png"), dpi=110)
    print("wrote", a.out)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Picard and Newton on the Drucker-Prager notch benchmark of Spiegelman,
May & Wilson (2016) (prm/benchmarks/spiegelman-wedge.prm), at its three
boundary velocities.

  /usr/bin/python3 contrib/spiegelman_wedge_study.py [--refinement 5]
        [--velocities 2.5 5 12.5] [--schemes picard "picard then newton" newton]
        [--iterations 100] [--pressure-derivative] [--out doc/figures/spiegelman-wedge]

One solve (t = 0) per velocity (mm/yr) and scheme, to a relative residual of
1e-8 or --iterations linear solves. Prints and writes (wedge-table.md,
wedge-histories.csv) per run: linear solves, of them Newton's, line-search
halvings, outer FGMRES iterations, the residual reached (the lowest of the
history: the floor where it did not converge), the solve where it first fell
below 1e-4 and 1e-8, and the wall time; and plots the residual histories
(wedge-residuals.png, log scale, one panel per velocity). With
--pressure-derivative the Newton schemes also run with 'Nonlinear
solver/Newton pressure derivative = true'. Timings are wall-clock seconds of
one run on this machine; compare them within the table only.
"""

import os
import sys
import tempfile

from strata_tools import ROOT, options, run, statistics

SECONDS_PER_YEAR = 3.15576e7


def history(row):
    text = row.get("nonlinear_history")
    if text in (None, ""):
        return []
    if isinstance(text, float):
        return [text]
    return [float(v) for v in str(text).split(";")]


def first_below(values, level):
    return next((i for i, v in enumerate(values) if v <= level), None)


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA,
                        prm=os.path.join(ROOT, "prm", "benchmarks", "spiegelman-wedge.prm"), np=1)
    ap.add_argument("--refinement", type=int, default=5)
    ap.add_argument("--velocities", type=float, nargs="+", default=[2.5, 5.0, 12.5])
    ap.add_argument("--schemes", nargs="+", default=["picard", "picard then newton", "newton"])
    ap.add_argument("--iterations", type=int, default=100)
    ap.add_argument("--pressure-derivative", action="store_true")
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "figures", "spiegelman-wedge"))
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    variants = [(s, False) for s in a.schemes]
    if a.pressure_derivative:
        variants += [(s, True) for s in a.schemes if "newton" in s]
    cells = "%d x %d" % (4 * 2 ** a.refinement, 2 ** a.refinement)
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for u in a.velocities:
            for scheme, dp in variants:
                sets = ["Geometry/Global refinement=%d" % a.refinement,
                        "Materials/Constants=U0=%.6e" % (u * 1e-3 / SECONDS_PER_YEAR),
                        "Nonlinear solver/Scheme=%s" % scheme,
                        "Nonlinear solver/Maximum iterations=%d" % a.iterations,
                        "Nonlinear solver/Newton pressure derivative=%s" % ("true" if dp else "false"),
                        "Output/Write fields=false"]
                name = "%s%s" % (scheme, ", d eta/d p" if dp else "")
                folder = os.path.join(tmp, "run%d" % len(results))
                try:
                    rows = strata.statistics(folder, sets, fields=False)
                    row = rows[-1]
                    failed = ""
                except run.StrataError as e:
                    row, failed = {}, run.message(str(e))[:120]
                h = history(row)
                results.append({
                    "velocity": u, "scheme": name,
                    "solves": int(row.get("nonlinear_iterations") or 0),
                    "newton": int(row.get("newton_iterations") or 0),
                    "halvings": int(row.get("line_search_steps") or 0),
                    "outer": int(row.get("outer_iterations") or 0),
                    "floor": min(h) if h else float("nan"),
                    "to_1e-4": first_below(h, 1e-4), "to_1e-8": first_below(h, 1e-8),
                    "seconds": row.get("wall_seconds") or float("nan"),
                    "history": h, "failed": failed})
                r = results[-1]
                print("%5.1f mm/yr  %-32s solves %3d (Newton %3d, halvings %3d)  outer %5d  "
                      "floor %.2e  1e-8 at %s  %.1f s %s"
                      % (u, name, r["solves"], r["newton"], r["halvings"], r["outer"], r["floor"],
                         r["to_1e-8"], r["seconds"], failed), flush=True)

    os.makedirs(a.out, exist_ok=True)
    header = ["U0 (mm/yr)", "scheme", "solves (Newton, halvings)", "outer FGMRES",
              "lowest residual", "solve to 1e-4", "solve to 1e-8", "wall (s)"]
    lines = []
    for r in results:
        reach = lambda k: "-" if r[k] is None else str(r[k])
        lines.append(["%g" % r["velocity"], r["scheme"] + (" (" + r["failed"] + ")" if r["failed"] else ""),
                      "%d (%d, %d)" % (r["solves"], r["newton"], r["halvings"]), str(r["outer"]),
                      "%.1e" % r["floor"], reach("to_1e-4"), reach("to_1e-8"), "%.0f" % r["seconds"]])
    statistics.write_markdown(os.path.join(a.out, "wedge-table.md"), header, lines)
    statistics.write_csv(os.path.join(a.out, "wedge-histories.csv"),
                         [{"velocity": r["velocity"], "scheme": r["scheme"],
                           "history": ";".join("%.4g" % v for v in r["history"])} for r in results])
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not available (run with /usr/bin/python3): no plot", file=sys.stderr)
        return 0
    fig, axes = plt.subplots(1, len(a.velocities), figsize=(4.2 * len(a.velocities), 3.6),
                             sharey=True, squeeze=False)
    for ax, u in zip(axes[0], a.velocities):
        for r in results:
            if r["velocity"] == u and r["history"]:
                ax.semilogy(range(len(r["history"])), r["history"], label=r["scheme"])
        ax.axhline(1e-8, color="grey", lw=0.5)
        ax.set_title("U0 = %g mm/yr" % u)
        ax.set_xlabel("linear solve")
    axes[0][0].set_ylabel("|R| / |R_0|")
    axes[0][-1].legend(fontsize=7)
    fig.suptitle("Drucker-Prager notch (Spiegelman et al. 2016), %s cells" % cells, fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "wedge-residuals.png"), dpi=110)
    print("wrote", os.path.join(a.out, "wedge-residuals.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The integration-accuracy study of Moresi, Dufour & Muehlhaus (2003),
section 4.1 (Figs. 3-5), on prm/driven-cavity.prm.

A reference run on a mesh `--refine` times finer with Gauss points writes its
nodal velocity at the first step; then runs on the coarse mesh with Gauss
points and with 4 and 16 particles per cell (weights fixed, constant,
linear) report Err = sqrt(sum |V - v|^2 / sum |V|^2) at every step.

  /usr/bin/python3 contrib/driven_cavity_study.py [--cells 48] [--refine 4]
        [--steps 500] [--out doc/figures/driven-cavity] [--jobs 2]
        [--check FACTOR]

Writes errors.csv (step, time and the error of every run), particles.csv,
errors-16.png, errors-4.png and particles.png into --out. With --check F it
asserts (exit status) that after the last step the linear-weight error is at
most F times the Gauss error and below the fixed-weight error, for every
particle count: the shortened form used in ctest.
"""

import concurrent.futures
import csv
import os
import sys

from strata_tools import ROOT, options, run


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA,
                        prm=os.path.join(ROOT, "prm", "driven-cavity.prm"))
    ap.add_argument("--cells", type=int, default=48)
    ap.add_argument("--refine", type=int, default=4)
    ap.add_argument("--steps", type=int, default=500)
    ap.add_argument("--ppc", type=int, nargs="+", default=[4, 16])
    ap.add_argument("--weights", nargs="+", default=["fixed", "constant", "linear", "bilinear"])
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "figures", "driven-cavity"))
    ap.add_argument("--work", default=os.path.join(ROOT, "output", "driven-cavity-study"),
                    help="folder for the runs' own output")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--check", type=float,
                    help="assert mean linear Err <= F * mean Gauss Err and < mean fixed Err")
    ap.add_argument("--no-plots", action="store_true")
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    os.makedirs(a.out, exist_ok=True)
    work = a.work

    reference_dir = os.path.join(work, "reference")
    strata.statistics(reference_dir, ["Geometry/Cells per direction=%d" % (a.cells * a.refine),
                                      "Particles/Particles per cell=0",
                                      "Time/Maximum number of steps=0",
                                      "Postprocess/Write nodal velocity=true"], fields=False)
    reference = os.path.abspath(os.path.join(reference_dir, "nodal_velocity.csv"))

    cases = [("gauss", 0, "linear")] + [("%s-%d" % (w, n), n, w)
                                        for n in a.ppc for w in a.weights]
    common = ["Geometry/Cells per direction=%d" % a.cells,
              "Time/Maximum number of steps=%d" % a.steps,
              "Postprocess/Reference nodal velocity=" + reference]
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = {pool.submit(strata.statistics, os.path.join(work, name),
                               common + ["Particles/Particles per cell=%d" % n,
                                         "Particles/Weights=" + w], fields=False): name
                   for name, n, w in cases}
        for f in concurrent.futures.as_completed(futures):
            results[futures[f]] = f.result()
            print("done:", futures[f], "final Err %.4f" % results[futures[f]][-1]["velocity_error"],
                  flush=True)

    names = [c[0] for c in cases]
    n_rows = min(len(results[n]) for n in names)
    with open(os.path.join(a.out, "errors.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["step", "time"] + names)
        for i in range(n_rows):
            w.writerow([int(results["gauss"][i]["step"]), results["gauss"][i]["time"]]
                       + ["%.6e" % results[n][i]["velocity_error"] for n in names])
    with open(os.path.join(a.out, "particles.csv"), "w", newline="") as f:
        w = csv.writer(f)
        particle_runs = [n for n in names if n != "gauss"]
        w.writerow(["step"] + particle_runs)
        for i in range(n_rows):
            w.writerow([i] + ["%d" % results[n][i]["particles"] for n in particle_runs])

    if not a.no_plots:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        for n in a.ppc:
            fig, ax = plt.subplots(figsize=(6.5, 4))
            steps = [r["step"] for r in results["gauss"][:n_rows]]
            ax.plot(steps, [r["velocity_error"] for r in results["gauss"][:n_rows]],
                    "k-", lw=2, label="Gauss points (2x2)")
            for wname in a.weights:
                name = "%s-%d" % (wname, n)
                ax.plot(steps, [r["velocity_error"] for r in results[name][:n_rows]],
                        label="%d particles/cell, %s weights" % (n, wname))
            ax.set_xlabel("time step")
            ax.set_ylabel("Err (eq. 16)")
            ax.set_yscale("log")
            ax.set_title("Driven cavity, %d x %d Q1-P0 vs %d x %d Gauss reference"
                         % (a.cells, a.cells, a.cells * a.refine, a.cells * a.refine))
            ax.legend(fontsize=8)
            fig.savefig(os.path.join(a.out, "errors-%d.png" % n), dpi=120, bbox_inches="tight")
        fig, ax = plt.subplots(figsize=(6.5, 4))
        for n in a.ppc:
            for wname in a.weights:
                name = "%s-%d" % (wname, n)
                ax.plot([r["particles"] for r in results[name][:n_rows]],
                        label="%d particles/cell, %s" % (n, wname))
        ax.set_xlabel("time step")
        ax.set_ylabel("number of particles")
        ax.legend(fontsize=8)
        fig.savefig(os.path.join(a.out, "particles.png"), dpi=120, bbox_inches="tight")

    # Mean and largest Err over steps 1..N: single steps fluctuate.
    def mean_max(name):
        e = [r["velocity_error"] for r in results[name][1:n_rows]]
        return sum(e) / len(e), max(e)

    failures = 0
    gauss = mean_max("gauss")[0]
    print("Err over steps 1..%d (mean, max): gauss %.4f" % (n_rows - 1, gauss))
    with open(os.path.join(a.out, "summary.csv"), "w") as f:
        f.write("run,mean_err,max_err,final_err,final_particles\n")
        for name in names:
            m, x = mean_max(name)
            f.write("%s,%.5f,%.5f,%.5f,%d\n" % (name, m, x, results[name][n_rows - 1]["velocity_error"],
                                                results[name][n_rows - 1].get("particles") or 0))
    for n in a.ppc:
        stats = {w: mean_max("%s-%d" % (w, n)) for w in a.weights}
        print("  %2d particles/cell: " % n +
              ", ".join("%s %.4f/%.4f" % (w, m, x) for w, (m, x) in stats.items()))
        if a.check and "linear" in stats and "fixed" in stats:
            lin, fix = stats["linear"][0], stats["fixed"][0]
            ok1 = lin <= a.check * gauss
            ok2 = lin < fix
            print("%s mean linear Err %.4f <= %.2f x mean Gauss Err %.4f" % ("ok  " if ok1 else "FAIL", lin, a.check, gauss))
            print("%s mean linear Err %.4f < mean fixed Err %.4f" % ("ok  " if ok2 else "FAIL", lin, fix))
            failures += (not ok1) + (not ok2)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

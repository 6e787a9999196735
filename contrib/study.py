#!/usr/bin/env python3
"""Study runner: sweep settings of a base prm, measure error against cost.

  /usr/bin/python3 contrib/study.py --prm BASE.prm --out DIR
        --sweep "Particles/Particles per cell=4,16" --sweep "Geometry/Global refinement=4,5,6"
        [--set "Subsection/Name=value" ...] [--where EXPR] [--error EXPR]
        [--import MODULE] [--jobs 2] [--np 1] [--cost cpu|wall] [--target 0.01]
        [--plot] [--work WORK]
  /usr/bin/python3 contrib/study.py --preset NAME [--jobs 2] [...]

Every combination of the --sweep lists (their Cartesian product; --where
EXPR keeps only those for which the Python expression is true, with the
combination's values as `s["Subsection/Name"]`, numbers where they parse)
runs once in WORK/<values>/ (default WORK: DIR/runs). The error of a run is
the Python expression --error, evaluated over its statistics.csv with these
names (contrib/strata_tools/statistics.py, evaluate):

  rows   every row as a dict (floats; text stays text; empty cells None)
  first, last   the first and the last row
  col(name)     one column as a list (rows without it left out)
  s      the run's settings (as in --where)
  math   and the modules given with --import (looked up in contrib/studies/
         and contrib/; a dotted name such as strata_tools.rayleigh_taylor
         is known by its last part)

A finished run leaves WORK/<values>/result.json; run the same command again
and finished runs are read, not repeated (resume after an interrupt, or add
values to a sweep). A run that fails (non-zero exit) is recorded with
Strata's message and no error, and is not repeated either; delete its
result.json to retry. --jobs runs that many at once (each with --np ranks).

DIR/results.csv gets one row per run: the swept settings, the error, the
cost, the CPU seconds of the run (all ranks, from the operating system),
Strata's own wall seconds, the peak memory over ranks, the steps, the Stokes
iterations (outer total, mean per solve; inner total), DoFs, particles, the
status, and whether the run is on the Pareto front of error against cost (no
other run is both cheaper and more accurate). The cost is the CPU time
(--cost cpu, the default: it does not change when other work shares the
cores, so studies can run with --jobs 2 on a busy machine; on an idle
machine one rank's CPU time is its wall time) or Strata's wall time
(--cost wall: run with --jobs 1 on an idle machine). DIR/pareto.png
(--plot) draws error against cost with the front joined; DIR/summary.md
lists the front and, with --target E, the cheapest run with error <= E.

--preset NAME runs a committed study (contrib/studies/<name>.py: its
arguments, then those of the command line), writing into doc/studies/NAME/.
"""

import argparse
import concurrent.futures
import csv
import hashlib
import importlib
import itertools
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

from strata_tools import ROOT, options, run, statistics

sys.path.insert(0, os.path.join(ROOT, "contrib", "studies"))


def parse_sweep(text):
    if "=" not in text:
        raise SystemExit("--sweep '%s': expected \"Subsection/Name=v1,v2,...\"" % text)
    name, values = text.split("=", 1)
    values = [v.strip() for v in values.split(",")] if values.strip() else [""]
    return name.strip(), values


def run_name(settings):
    """The folder of one combination: its values in sweep order (the names
    are in results.csv), e.g. Q1-P0_5_16_harmonic."""
    name = "_".join(str(v).replace("/", "-").replace(" ", "-") for v in settings.values())
    name = re.sub(r"[^A-Za-z0-9_.+=-]", "", name)
    if len(name) > 100:
        name = name[:80] + "-" + hashlib.sha1(name.encode()).hexdigest()[:10]
    return name or "base"


def one_run(a, settings, modules):
    name = run_name(settings)
    directory = os.path.join(a.work, name)
    result_file = os.path.join(directory, "result.json")
    if os.path.exists(result_file):
        with open(result_file) as f:
            result = json.load(f)
        result["resumed"] = True
        if result["status"] != "ok" and os.path.exists(os.path.join(directory, "log.txt")):
            with open(os.path.join(directory, "log.txt")) as f:
                result["message"] = run.message(f.read())
        return result
    os.makedirs(directory, exist_ok=True)
    # An unfinished run starts afresh: Strata refuses to start next to the
    # checkpoints an interrupted run left (they would mix with the new run's).
    shutil.rmtree(os.path.join(directory, "checkpoints"), ignore_errors=True)
    sets = list(a.set) + ["%s=%s" % kv for kv in settings.items()] + \
        ["Output directory=" + directory]
    if not a.fields:
        sets.append("Output/Write fields=false")
    start = time.time()
    log = os.path.join(directory, "log.txt")
    with open(log, "w") as out:
        p = run.start(a.strata, a.prm, a.np, a.mpiexec, sets, stdout=out,
                      stderr=subprocess.STDOUT)
        # The child's own CPU time (all ranks under mpiexec): unlike the wall
        # time it does not grow when other work shares the cores.
        _, status, usage = os.wait4(p.pid, 0)
        p.returncode = os.waitstatus_to_exitcode(status)
    elapsed = time.time() - start
    with open(log) as f:
        text = f.read()
    result = {"name": name, "settings": settings, "elapsed_seconds": elapsed,
              "cpu_seconds": usage.ru_utime + usage.ru_stime,
              "exit": p.returncode, "status": "ok", "message": ""}
    rows = []
    if os.path.exists(os.path.join(directory, "statistics.csv")):
        rows = statistics.read(directory)
    if p.returncode != 0:
        result["status"] = "failed"
        result["message"] = run.message(text)
    if rows:
        last = rows[-1]
        outer = [r.get("outer_iterations") or 0 for r in rows]
        result["wall_seconds"] = last.get("wall_seconds") or elapsed
        result.update(
            cost_seconds=result["cpu_seconds"] if a.cost == "cpu" else result["wall_seconds"],
            peak_memory_MB=max(r.get("peak_memory_MB") or 0 for r in rows),
            steps=int(last.get("step") or 0),
            outer_iterations=sum(outer), outer_per_solve=sum(outer) / len(outer),
            inner_iterations=sum(r.get("inner_iterations") or 0 for r in rows),
            dofs=int(last.get("dofs") or 0), particles=int(last.get("particles") or 0))
        if result["status"] == "ok":
            try:
                result["error"] = statistics.evaluate(a.error, rows, settings, modules)
            except Exception as e:  # a bad expression is the user's: say which
                raise SystemExit("--error '%s' on %s: %s: %s"
                                 % (a.error, directory, type(e).__name__, e))
    elif result["status"] == "ok":
        result["status"] = "failed"
        result["message"] = "no statistics.csv"
    tmp = result_file + ".tmp"
    with open(tmp, "w") as f:
        json.dump(result, f, indent=1)
    os.replace(tmp, result_file)
    return result


def pareto(results):
    """Mark the runs that no other run beats in both error and cost."""
    ok = [r for r in results if r.get("error") is not None and math.isfinite(r["error"])]
    for r in results:
        r["pareto"] = False
    for r in ok:
        r["pareto"] = not any(o is not r and o["cost_seconds"] <= r["cost_seconds"] and
                              o["error"] <= r["error"] and
                              (o["cost_seconds"] < r["cost_seconds"] or o["error"] < r["error"])
                              for o in ok)
    return sorted((r for r in ok if r["pareto"]), key=lambda r: r["cost_seconds"])


# The committed studies (contrib/studies/<name>.py, results in doc/studies/).
PRESETS = ["solcx-particles", "driven-cavity", "maxwell-buildup", "blankenbach-1a", "rayleigh-taylor",
           "adaptivity-solcx", "adaptivity-sinking-block"]

COLUMNS = ["error", "cost_seconds", "cpu_seconds", "wall_seconds", "peak_memory_MB", "steps", "outer_iterations",
           "outer_per_solve", "inner_iterations", "dofs", "particles", "pareto", "status",
           "message"]


def label(r, swept):
    return ", ".join("%s %s" % (k.split("/")[-1], r["settings"][k]) for k in swept)


def write_outputs(a, results, swept):
    front = pareto(results)
    tmp = os.path.join(a.out, "results.csv.tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(swept + COLUMNS)
        for r in results:
            row = [r["settings"][k] for k in swept]
            for c in COLUMNS:
                v = r.get(c, "")
                row.append("%.6g" % v if isinstance(v, float) else v)
            w.writerow(row)
    os.replace(tmp, os.path.join(a.out, "results.csv"))

    lines = ["# Study: %s" % (a.title or os.path.basename(a.prm)), "",
             "Base: `%s`; fixed settings: %s; error: `%s`." %
             (os.path.relpath(a.prm, ROOT),
              ", ".join("`%s`" % s.replace(ROOT + os.sep, "") for s in a.set) or "none",
              a.error), "",
             "Pareto front (error against cost; cost = %s):" % (
                 "CPU seconds of the run" if a.cost == "cpu" else "Strata's wall seconds"), "",
             "| %s | error | cost (s) | memory (MB) | steps | outer its/solve |" %
             " | ".join(k.split("/")[-1] for k in swept),
             "|" + "---|" * (len(swept) + 5)]
    for r in front:
        lines.append("| %s | %.3g | %.3g | %.0f | %d | %.1f |" % (
            " | ".join(str(r["settings"][k]) for k in swept), r["error"], r["cost_seconds"],
            r["peak_memory_MB"], r["steps"], r["outer_per_solve"]))
    failed = [r for r in results if r["status"] != "ok"]
    if a.target is not None:
        good = [r for r in front if r["error"] <= a.target]
        lines += [""]
        if good:
            lines.append("Cheapest run with error <= %g: %s (error %.3g, %.3g s)."
                         % (a.target, label(good[0], swept), good[0]["error"],
                            good[0]["cost_seconds"]))
        else:
            lines.append("No run reaches error <= %g." % a.target)
    if failed:
        lines += ["", "Runs that stopped (%d):" % len(failed), ""]
        lines += ["- %s: %s" % (label(r, swept), r["message"]) for r in failed]
    with open(os.path.join(a.out, "summary.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    if a.plot:
        plot(a, results, front, swept)


def plot(a, results, front, swept):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = [r for r in results if r.get("error") is not None and r["error"] > 0]
    colour_key = a.colour or (swept[0] if swept else None)
    marker_key = a.marker or next((k for k in swept if k != colour_key), None)
    colours = sorted({r["settings"][colour_key] for r in ok}, key=str) if colour_key else [""]
    markers = sorted({r["settings"][marker_key] for r in ok}, key=str) if marker_key else [""]
    symbols = "osD^vP*X<>"
    fig, ax = plt.subplots(figsize=(7, 4.8))
    for i, c in enumerate(colours):
        for j, m in enumerate(markers):
            sel = [r for r in ok if (not colour_key or r["settings"][colour_key] == c) and
                   (not marker_key or r["settings"][marker_key] == m)]
            if not sel:
                continue
            name = ", ".join(x for x in [
                ("%s %s" % (colour_key.split("/")[-1], c)) if colour_key else "",
                ("%s %s" % (marker_key.split("/")[-1], m)) if marker_key else ""] if x)
            ax.scatter([r["cost_seconds"] for r in sel], [r["error"] for r in sel],
                       color="C%d" % (i % 10), marker=symbols[j % len(symbols)], s=30,
                       label=name, zorder=3)
    ax.plot([r["cost_seconds"] for r in front], [r["error"] for r in front], "k--", lw=1,
            zorder=2, label="Pareto front")
    for r in front:
        others = [k for k in swept if k not in (colour_key, marker_key)]
        if others:
            ax.annotate(", ".join(str(r["settings"][k]) for k in others),
                        (r["cost_seconds"], r["error"]), fontsize=6,
                        xytext=(3, 3), textcoords="offset points")
    if a.target is not None:
        ax.axhline(a.target, color="grey", lw=0.8, ls=":")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("cost: CPU seconds" if a.cost == "cpu" else "cost: wall seconds")
    ax.set_ylabel(a.error_label or "error")
    ax.set_title(a.title or os.path.basename(a.prm), fontsize=10)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1), borderaxespad=0)
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    fig.savefig(os.path.join(a.out, "pareto.png"), dpi=120, bbox_inches="tight")


def parser():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    options.add_run_options(ap, strata=options.DEFAULT_STRATA)
    ap.add_argument("--preset", help="a committed study: " + ", ".join(PRESETS))
    ap.add_argument("--out", required=True)
    ap.add_argument("--work", help="folder for the runs (default OUT/runs)")
    ap.add_argument("--sweep", action="append", default=[], help='"Subsection/Name=v1,v2"')
    ap.add_argument("--where", help="keep combinations for which this is true")
    ap.add_argument("--error", default="last['u_L2']")
    ap.add_argument("--error-label", help="y axis label")
    ap.add_argument("--import", dest="modules", action="append", default=[])
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--cost", choices=["cpu", "wall"], default="cpu",
                    help="cpu: the run's CPU seconds (all ranks; default); wall: Strata's "
                         "own wall seconds")
    ap.add_argument("--target", type=float, help="report the cheapest run below this error")
    ap.add_argument("--fields", action="store_true", help="keep the field output")
    ap.add_argument("--plot", action="store_true")
    ap.add_argument("--colour", help="swept setting that colours the points")
    ap.add_argument("--marker", help="swept setting that picks the marker")
    ap.add_argument("--title")
    return ap


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    # A preset (contrib/studies/<name>.py) gives the arguments of a committed
    # study; arguments on the command line come after and win.
    first = argparse.ArgumentParser(add_help=False)
    first.add_argument("--preset")
    known, rest = first.parse_known_args(argv)
    preset = None
    if known.preset:
        try:
            preset = importlib.import_module(known.preset.replace("-", "_"))
        except ImportError:
            raise SystemExit("--preset '%s': no such study; the committed ones: %s"
                             % (known.preset, ", ".join(PRESETS)))
        rest = list(preset.ARGUMENTS) + rest
    a = parser().parse_args(rest)
    if preset is not None and hasattr(preset, "prepare"):
        preset.prepare(a)
    if not os.path.exists(a.strata):
        raise SystemExit("no strata executable at %s (build it, or give --strata)" % a.strata)
    sweeps = [parse_sweep(s) for s in a.sweep]
    swept = [name for name, _ in sweeps]
    modules = {m.rsplit(".", 1)[-1]: importlib.import_module(m) for m in a.modules}
    combos = []
    for values in itertools.product(*[v for _, v in sweeps]):
        settings = dict(zip(swept, values))
        if a.where and not statistics.evaluate(a.where, [{}], settings):
            continue
        combos.append(settings)
    a.work = a.work or os.path.join(a.out, "runs")
    os.makedirs(a.work, exist_ok=True)
    os.makedirs(a.out, exist_ok=True)
    print("%d runs (%s)" % (len(combos), os.path.relpath(a.out)), flush=True)
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = [pool.submit(one_run, a, s, modules) for s in combos]
        for f in concurrent.futures.as_completed(futures):
            r = f.result()
            results.append(r)
            print("%-4s %s: %s" % ("" if r.get("resumed") else "ran", label(r, swept),
                                   ("error %.3g, %.3g s" % (r["error"], r["cost_seconds"]))
                                   if r.get("error") is not None else r["status"] + " " +
                                   r["message"]), flush=True)
    order = {run_name(s): i for i, s in enumerate(combos)}
    results.sort(key=lambda r: order[r["name"]])
    write_outputs(a, results, swept)
    return 0


if __name__ == "__main__":
    sys.exit(main())

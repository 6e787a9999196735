#!/usr/bin/env python3
"""Uniform against adaptive meshes on the sinking block (doc/adaptivity.md).

Runs prm/sinking-block.prm (Q2-P1disc, 16 particles per cell) to --end-time
on uniform meshes of --uniform levels and on adaptive meshes that refine
the block's faces (material interface) to each of --adaptive maximum levels
from a base of --base levels lower, adapting every --interval steps after
two initial adaptations; the finest uniform mesh is the reference. Prints,
per run: cells (mean over the steps), steps, wall seconds, the block's mean
height and vrms at the end with their differences from the reference, and
the share of the adaptations in the run's wall time and the largest share
of an adaptation in the wall time of the step it happens in.

  /usr/bin/python3 contrib/adaptivity_sinking_block.py [--end-time 1000]
        [--uniform 5 6 7] [--adaptive 6 7] [--base 3] [--interval 5]
        [--out doc/benchmarks]

writes adaptivity-sinking-block.csv and adaptivity-sinking-block-table.md
into --out.
"""

import os
import sys
import tempfile

from strata_tools import ROOT, options, run, statistics

PRM = os.path.join(ROOT, "prm", "sinking-block.prm")


def main():
    ap = options.parser(__doc__, strata=options.DEFAULT_STRATA, prm=None)
    ap.add_argument("--end-time", type=float, default=1000)
    ap.add_argument("--uniform", type=int, nargs="+", default=[5, 6, 7])
    ap.add_argument("--adaptive", type=int, nargs="+", default=[6, 7])
    ap.add_argument("--base", type=int, default=3,
                    help="adaptive runs: minimum level = maximum level - base")
    ap.add_argument("--interval", type=int, default=5)
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "benchmarks"))
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    common = ["Time/End time=%g" % a.end_time, "Output/Write fields=false",
              "Geometry/Cells per direction=1, 1"]
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        for level in a.uniform:
            runs.append(("uniform", level, level, strata.statistics(
                os.path.join(tmp, "u%d" % level), common + ["Geometry/Global refinement=%d" % level],
                prm=PRM, fields=False)))
        for level in a.adaptive:
            low = level - a.base
            runs.append(("adaptive", low, level, strata.statistics(
                os.path.join(tmp, "a%d" % level), common + [
                    "Geometry/Global refinement=%d" % low,
                    "Adaptivity/Interval=%d" % a.interval,
                    "Adaptivity/Initial adaptation steps=%d" % a.base,
                    "Adaptivity/Minimum refinement level=%d" % low,
                    "Adaptivity/Maximum refinement level=%d" % level],
                prm=PRM, fields=False)))
    reference = max((r for r in runs if r[0] == "uniform"), key=lambda r: r[2])[3][-1]
    rows = []
    for kind, low, high, s in runs:
        last = s[-1]
        cells = sum(r.get("cells", 4 ** high) for r in s) / len(s)
        adapt = sum(r.get("adapt_seconds", 0.0) for r in s)
        # The adaptation against the step it happens in (its wall time).
        shares = [r["adapt_seconds"] / (r["wall_seconds"] - q["wall_seconds"])
                  for q, r in zip(s, s[1:]) if r.get("adapt_seconds", 0.0) > 0]
        rows.append({
            "mesh": kind, "levels": "%d" % high if kind == "uniform" else "%d-%d" % (low, high),
            "cells": cells, "steps": len(s) - 1, "wall_s": last["wall_seconds"],
            "height": last["block_mean_height"], "vrms": last["vrms"],
            "height_error": abs(last["block_mean_height"] - reference["block_mean_height"]),
            "vrms_error": abs(last["vrms"] - reference["vrms"]) / reference["vrms"],
            "adapt_share": adapt / last["wall_seconds"],
            "adapt_step_share": max(shares) if shares else 0.0})
        print(", ".join("%s %s" % (k, ("%.4g" % v) if isinstance(v, float) else v)
                        for k, v in rows[-1].items()), flush=True)
    os.makedirs(a.out, exist_ok=True)
    statistics.write_csv(os.path.join(a.out, "adaptivity-sinking-block.csv"), rows)
    statistics.write_markdown(
        os.path.join(a.out, "adaptivity-sinking-block-table.md"),
        ["mesh", "levels", "cells (mean)", "steps", "wall s", "block mean height",
         "difference from the finest uniform", "vrms", "relative difference", "adaptation share",
         "largest share of its step"],
        [[r["mesh"], r["levels"], "%.0f" % r["cells"], "%d" % r["steps"], "%.1f" % r["wall_s"],
          "%.6f" % r["height"], "%.1e" % r["height_error"], "%.5e" % r["vrms"],
          "%.1e" % r["vrms_error"], "%.1f%%" % (100 * r["adapt_share"]),
          "%.0f%%" % (100 * r["adapt_step_share"])] for r in rows])
    print("wrote", os.path.join(a.out, "adaptivity-sinking-block-table.md"))


if __name__ == "__main__":
    sys.exit(main())

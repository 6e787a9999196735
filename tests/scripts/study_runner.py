#!/usr/bin/env python3
"""The study runner (contrib/study.py) on a small Maxwell sweep: one row per
combination kept by --where, the errors it evaluates (the exponential
update at dt = dte is exact), a failed run recorded with Strata's message,
the Pareto front checked against its definition, and a second call that
resumes instead of running again.

  study_runner.py --strata build/strata
"""

import csv
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import ROOT, checks, options  # noqa: E402


def main():
    ap = options.parser(__doc__, prm=None, sets=False)
    a = ap.parse_args()
    c = checks.Checks()
    check = c.check

    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sys.executable, os.path.join(ROOT, "contrib", "study.py"), "--strata", a.strata,
               "--prm", os.path.join(ROOT, "prm", "maxwell-buildup.prm"), "--out", tmp,
               "--set", "Time/End time=1",
               "--sweep", "Materials/Stress update=paper,exponential,bogus",
               "--sweep", "Materials/Elastic time step=0.5,0.25",
               "--sweep", "Time/Fixed time step=0.5,0.25",
               "--where", 's["Time/Fixed time step"] <= s["Materials/Elastic time step"]'
                          ' and (s["Materials/Stress update"] != "bogus"'
                          ' or s["Time/Fixed time step"] == 0.5)',
               "--import", "maxwell_error", "--error", "maxwell_error.buildup(rows)",
               "--jobs", "2", "--target", "0.01"]
        first = subprocess.run(cmd, capture_output=True, text=True)
        print(first.stdout[-3000:], first.stderr[-2000:])
        check(first.returncode == 0, "the study runs (exit %d)" % first.returncode)
        with open(os.path.join(tmp, "results.csv")) as f:
            rows = list(csv.DictReader(f))
        # paper/exponential: (0.5, 0.5), (0.5, 0.25), (0.25, 0.25); bogus: (0.5, 0.5).
        check(len(rows) == 7, "%d rows, expected 7" % len(rows))
        ok = [r for r in rows if r["status"] == "ok"]
        bad = [r for r in rows if r["status"] != "ok"]
        check(len(ok) == 6 and len(bad) == 1, "6 runs ok and 1 failed")
        check(all("Stress update" in r["message"] for r in bad),
              "the failed run keeps Strata's message naming the parameter")
        exact = [float(r["error"]) for r in ok if r["Materials/Stress update"] == "exponential"
                 and r["Materials/Elastic time step"] == r["Time/Fixed time step"]]
        check(len(exact) == 2 and max(exact) < 1e-8,
              "exponential update at dt = dte is exact: %s" % exact)
        paper = [float(r["error"]) for r in ok if r["Materials/Stress update"] == "paper"]
        check(all(e > 1e-3 for e in paper), "the paper's update has a first-order error")
        for r in ok:
            cost, err = float(r["cost_seconds"]), float(r["error"])
            dominated = any(float(o["cost_seconds"]) <= cost and float(o["error"]) <= err and
                            (float(o["cost_seconds"]) < cost or float(o["error"]) < err)
                            for o in ok if o is not r)
            check((r["pareto"] == "True") == (not dominated),
                  "Pareto mark of %s/%s/%s" % (r["Materials/Stress update"],
                                               r["Materials/Elastic time step"],
                                               r["Time/Fixed time step"]))
            check(float(r["cpu_seconds"]) > 0 and float(r["wall_seconds"]) > 0,
                  "CPU and wall seconds recorded")
        summary = open(os.path.join(tmp, "summary.md")).read()
        check("Cheapest run with error <= 0.01: Stress update exponential" in summary,
              "the summary names the cheapest run below the target")
        second = subprocess.run(cmd, capture_output=True, text=True)
        check(second.returncode == 0 and "\nran " not in second.stdout
              and second.stdout.count("\n     ") == 7,
              "the second call resumes all 7 runs and runs none")
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

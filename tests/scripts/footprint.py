#!/usr/bin/env python3
"""A scene stores only what its physics needs: run one step and compare what
each particle carries (the setup line's property list) and whether a
temperature field exists with what is expected.

  footprint.py --strata build/strata --prm P [--set ...]
               --properties material reference_weight weight [--temperature]
"""

import argparse
import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import strata_run  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--strata", required=True)
    ap.add_argument("--prm", required=True)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--properties", nargs="+", required=True)
    ap.add_argument("--temperature", action="store_true", help="the scene has a temperature field")
    a = ap.parse_args()
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        p = strata_run.run(a.strata, a.prm, a.np, a.mpiexec,
                           a.set + ["Time/Maximum number of steps=1", "Time/End time=0",
                                    "Output/Write fields=false", "Output directory=" + tmp])
        columns = set(strata_run.read_statistics(tmp)[-1].keys())
    setup = next(l for l in p.stdout.splitlines() if l.startswith("Strata:"))
    print(setup)
    m = re.search(r"(\d+) properties:([^)]*)\)", setup)
    found = m.group(2).split() if m else []
    if found != a.properties or (m and int(m.group(1)) != len(found)):
        failures.append("particles carry %s, expected %s" % (found, a.properties))
    has_temperature = "temperature Q" in setup
    if has_temperature != a.temperature:
        failures.append("temperature field %s, expected %s" % (
            "present" if has_temperature else "absent", "one" if a.temperature else "none"))
    stress_columns = sorted(c for c in columns if c.startswith("stress_"))
    if bool(stress_columns) != any(x.startswith("stress") for x in a.properties):
        failures.append("stress statistics %s do not match the properties" % stress_columns)
    if any(c.startswith("temperature_") for c in columns) != a.temperature:
        failures.append("temperature statistics do not match")
    for f in failures:
        print("FAIL: " + f)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""A scene stores only what its physics needs: run one step and compare what
each particle carries (the setup line's property list) and whether a
temperature field exists with what is expected.

  footprint.py --strata build/strata --prm P [--set ...]
               --properties material reference_weight weight [--temperature]
"""

import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run, statistics  # noqa: E402


def main():
    ap = options.parser(__doc__)
    ap.add_argument("--properties", nargs="+", required=True)
    ap.add_argument("--temperature", action="store_true", help="the scene has a temperature field")
    a = ap.parse_args()
    c = checks.Checks()
    with tempfile.TemporaryDirectory() as tmp:
        p = run.Strata.from_args(a).run(["Time/Maximum number of steps=1", "Time/End time=0",
                                         "Output/Write fields=false", "Output directory=" + tmp])
        columns = set(statistics.read(tmp)[-1].keys())
    setup = run.setup_line(p.stdout)
    print(setup)
    m = re.search(r"(\d+) properties:([^)]*)\)", setup)
    found = m.group(2).split() if m else []
    if found != a.properties or (m and int(m.group(1)) != len(found)):
        c.fail("particles carry %s, expected %s" % (found, a.properties))
    has_temperature = "temperature Q" in setup
    if has_temperature != a.temperature:
        c.fail("temperature field %s, expected %s" % (
            "present" if has_temperature else "absent", "one" if a.temperature else "none"))
    stress_columns = sorted(k for k in columns if k.startswith("stress_"))
    if bool(stress_columns) != any(x.startswith("stress") for x in a.properties):
        c.fail("stress statistics %s do not match the properties" % stress_columns)
    if any(k.startswith("temperature_") for k in columns) != a.temperature:
        c.fail("temperature statistics do not match")
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

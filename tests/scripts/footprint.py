#!/usr/bin/env python3
"""A scene stores only what its physics needs: run one step and compare what
each particle carries (the setup line's property list) and whether a
temperature field exists with what is expected.

  footprint.py --strata build/strata --prm P [--set ...]
               --properties material reference_weight weight [--temperature]
               [--memory-refinement 5 --memory-ppc 16 64 --max-bytes-per-particle 300
                --estimate-factor 1.5]

With --memory-ppc P1 P2 it also measures the memory: two one-step runs at
--memory-refinement with P1 and P2 particles per cell, whose difference in
peak resident memory (peak_memory_MB, VmHWM) over the difference in
particles is the cost of one particle. It must be at least the particle's
stored data, 8 (2 dim + K) + 8 bytes for K properties (position, reference
position, properties, id; doc/memory.md), and at most
--max-bytes-per-particle; and the start-up line's estimate ('estimated
memory X GB') must be within --estimate-factor of the measured peak.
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
    ap.add_argument("--memory-refinement", type=int, default=5)
    ap.add_argument("--memory-ppc", type=int, nargs=2, metavar=("P1", "P2"))
    ap.add_argument("--max-bytes-per-particle", type=float)
    ap.add_argument("--estimate-factor", type=float, default=1.5)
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
    if a.memory_ppc:
        measure_memory(a, c, len(found), 3 if "3D" in setup.split(",")[0] else 2)
    return c.finish()


def measure_memory(a, c, n_properties, dim):
    runs = []
    for ppc in a.memory_ppc:
        with tempfile.TemporaryDirectory() as tmp:
            p = run.Strata.from_args(a).run([
                "Geometry/Global refinement=%d" % a.memory_refinement,
                "Particles/Particles per cell=%d" % ppc, "Time/Maximum number of steps=1",
                "Time/End time=0", "Output/Write fields=false", "Output directory=" + tmp])
            rows = statistics.read(tmp)
            last = rows[-1]
            # peak_memory_MB is VmHWM in MiB; the estimate is in GB (1e9).
            peak = max(r["peak_memory_MB"] for r in rows) * 1.048576
        m = re.search(r"estimated memory ([0-9.e+-]+) GB", run.setup_line(p.stdout))
        estimate = float(m.group(1)) * 1e3 if m else None
        runs.append((last["particles"], peak, estimate))
        print("%d per cell: %d particles, peak %.1f MB, estimate %s MB"
              % (ppc, last["particles"], peak,
                 "%.0f" % estimate if estimate else "none"))
    (n1, m1, e1), (n2, m2, e2) = runs
    per_particle = (m2 - m1) * 1e6 / (n2 - n1)  # MB = 1e6 bytes here
    stored = 8 * (2 * dim + n_properties) + 8
    c.check(per_particle >= stored,
            "%.0f bytes per particle at least the %d stored (%d properties)"
            % (per_particle, stored, n_properties))
    if a.max_bytes_per_particle:
        c.check(per_particle <= a.max_bytes_per_particle,
                "%.0f bytes per particle at most %g" % (per_particle, a.max_bytes_per_particle))
    for n, peak, estimate in runs:
        ok = estimate is not None and 1 / a.estimate_factor <= estimate / peak <= a.estimate_factor
        c.check(ok, "estimate %s MB within a factor %g of the peak %.0f MB"
                % ("%.0f" % estimate if estimate else "missing", a.estimate_factor, peak))


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Free-surface runs against their references (doc/free-surface.md).

  /usr/bin/python3 contrib/free_surface.py relaxation OUTPUT_DIRECTORY [...]
      the relaxation time of prm/benchmarks/topography-relaxation.prm runs
      (Crameri et al. 2012, case 1): the fit of ln(amplitude) over the run
      (half the difference of the surface's highest and lowest points)
      against the linear solution, 14.81 kyr
  /usr/bin/python3 contrib/free_surface.py topography OUTPUT_DIRECTORY [...]
      the surface's highest and lowest point over time (km, Myr), e.g. of
      prm/benchmarks/free-surface-rayleigh-taylor.prm runs (--top: the box
      top, default 500 km)
"""

import argparse
import sys

from strata_tools import statistics
from strata_tools import topography_relaxation as tr

YEAR = 3.15576e7


def relaxation(runs):
    case = tr.CRAMERI_CASE_1
    exact = tr.case_time(case)
    for d in runs:
        rows = statistics.read(d)
        tau = tr.measured_time(rows)
        print("%s: tau %.4f kyr, linear solution %.4f kyr: %+.2f%% (%d steps, %.1f s)"
              % (d, tau / YEAR / 1e3, exact / YEAR / 1e3, 100 * (tau / exact - 1), len(rows) - 1,
                 rows[-1]["wall_seconds"]))


def topography(runs, top):
    for d in runs:
        print(d)
        print("  %10s %12s %12s" % ("t (Myr)", "max (km)", "min (km)"))
        for r in statistics.read(d):
            print("  %10.4f %12.4f %12.4f" % (r["time"] / YEAR / 1e6, (r["surface_max"] - top) / 1e3,
                                             (r["surface_min"] - top) / 1e3))


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["relaxation", "topography"])
    ap.add_argument("runs", nargs="+", help="output directories")
    ap.add_argument("--top", type=float, default=5e5, help="the box top (m), for topography")
    a = ap.parse_args()
    if a.what == "relaxation":
        relaxation(a.runs)
    else:
        topography(a.runs, a.top)
    return 0


if __name__ == "__main__":
    sys.exit(main())

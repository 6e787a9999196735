#!/usr/bin/env python3
"""The first maximum of vrms of Rayleigh-Taylor runs (prm/rayleigh-taylor.prm)
against the published values of van Keken et al. (1997).

  /usr/bin/python3 contrib/rayleigh_taylor.py OUTPUT_DIRECTORY [...]

prints, per run (the folder with its statistics.csv): the time and vrms of
the first maximum (refined by a parabola through the largest sample and its
neighbours), their relative differences from the reference (3.0916e-3 at t =
208.99), the growth rate of ln vrms over 20 <= t <= 100 (linear stability:
0.01094), the steps, the mean cell count and the wall seconds; then the
published values of the codes compared in the paper.
"""

import argparse
import sys

from strata_tools import rayleigh_taylor as rt, statistics


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="output directories")
    a = ap.parse_args()
    for d in a.runs:
        rows = statistics.read(d)
        t, v = rt.peak(rows)
        ev, et = rt.errors(rows)
        cells = [r.get("cells") for r in rows if r.get("cells") is not None]
        print("%s: first maximum vrms %.5e (%+.2f%%) at t = %.2f (%+.2f%%); growth rate %.5f; "
              "%d steps, %s cells, %.1f s"
              % (d, v, 100 * ev, t, 100 * et, rt.growth_rate(rows, 20, 100), len(rows) - 1,
                 "%.0f" % (sum(cells) / len(cells)) if cells else "uniform",
                 rows[-1]["wall_seconds"]))
    print("published (van Keken et al. 1997; Tackley & King 2003):")
    for name, v, t in rt.PUBLISHED:
        print("  %-50s vrms %.5e at t = %.2f" % (name, v, t))
    print("  linear stability growth rate %.5f" % rt.GROWTH_RATE)


if __name__ == "__main__":
    sys.exit(main())

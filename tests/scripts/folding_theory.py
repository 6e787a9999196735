#!/usr/bin/env python3
"""The linear folding theory of one viscous layer (thick and thin plate):

    folding_theory.py            prints the table
    folding_theory.py --check    runs its self test; exit status 1 on failure

The theory itself is contrib/strata_tools/folding_theory.py (doc/folding.md),
shared with contrib/folding_figures.py."""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import folding_theory  # noqa: E402

if __name__ == "__main__":
    sys.exit(folding_theory.main(sys.argv))

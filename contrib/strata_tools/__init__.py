"""Helpers shared by the scripts in contrib/ and tests/scripts/.

  run         run Strata, alone or under mpiexec, with --set options, a
              timeout and a clear message when it fails
  options     the command-line options every script takes (--strata,
              --prm, --np, --mpiexec, --set)
  statistics  read statistics.csv (and the other tables of a run) as rows
              or columns; write result tables (CSV, Markdown)
  vtu         read the field and particle output with VTK's own reader
  folders     checksums of an output folder, a work folder that is removed
              afterwards
  checks      print and count the checks of a test, its exit status
  analytic    published and analytic answers (Blankenbach, the extension's
              elastic loading)
  folding_theory  the thick- and thin-plate folding theory

Standard library only, except vtu (python3-vtk9, numpy) and numpy where
folding_theory finds it. The scripts in contrib/ import the package
directly (contrib/ is their own folder); those in tests/scripts/ put
contrib/ on sys.path first, from the path of their own file.
"""

import os

# The repository's root folder.
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

"""The command-line options that the scripts share.

  add_run_options(parser, ...)   --strata, --prm, --np, --mpiexec, --set
  parser(doc, ...)               an ArgumentParser with them, described by
                                 the first paragraph of @p doc
"""

import argparse
import os

from . import ROOT

# Where contrib/setup.sh builds strata.
DEFAULT_STRATA = os.path.join(ROOT, "build", "strata")
REQUIRED = object()


def add_run_options(ap, strata=REQUIRED, prm=REQUIRED, np=1, mpiexec=True, sets=True):
    """Add the options of running Strata to the ArgumentParser @p ap:
    --strata (required, or with @p strata as its default), --prm (required,
    with @p prm as its default, or none for prm=None), --np (ranks, default
    @p np; none for np=None), --mpiexec (unless mpiexec=False) and --set
    (repeatable "Subsection/Name=value" overrides, unless sets=False).
    tests/CMakeLists.txt gives every script test --strata, --np and
    --mpiexec. Returns @p ap."""
    def add(name, default, **kwargs):
        if default is REQUIRED:
            ap.add_argument(name, required=True, **kwargs)
        else:
            ap.add_argument(name, default=default, **kwargs)

    add("--strata", strata, help="the strata executable")
    if prm is not None:
        add("--prm", prm, help="the parameter file")
    if np is not None:
        ap.add_argument("--np", type=int, default=np, help="MPI ranks (default %(default)s)")
    if mpiexec:
        ap.add_argument("--mpiexec", default="mpiexec", help="the MPI launcher")
    if sets:
        ap.add_argument("--set", action="append", default=[], metavar="SUBSECTION/NAME=VALUE",
                        help="override a parameter of every run (repeatable)")
    return ap


def parser(doc=None, **kwargs):
    """An ArgumentParser described by the first paragraph of @p doc (a
    script's __doc__) with add_run_options(**kwargs)."""
    ap = argparse.ArgumentParser(description=doc.strip().split("\n\n")[0] if doc else None,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    return add_run_options(ap, **kwargs)

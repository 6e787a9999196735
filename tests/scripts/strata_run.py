"""Helpers shared by the test scripts: run strata (optionally under MPI) and
read its statistics.csv. Standard library only."""

import csv
import os
import subprocess


def command(strata, prm, np=1, mpiexec="mpiexec", sets=()):
    cmd = [strata, prm]
    for s in sets:
        cmd += ["--set", s]
    if np > 1:
        cmd = [mpiexec, "-n", str(np)] + cmd
    return cmd


def environment():
    env = dict(os.environ)
    # Open MPI refuses root and more ranks than cores without these.
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    return env


def run(strata, prm, np=1, mpiexec="mpiexec", sets=(), check=True):
    """Run strata; return the CompletedProcess (stdout and stderr as text)."""
    p = subprocess.run(command(strata, prm, np, mpiexec, sets),
                       capture_output=True, text=True, env=environment())
    if check and p.returncode != 0:
        raise RuntimeError("strata failed (exit %d):\n%s\n%s"
                           % (p.returncode, p.stdout, p.stderr))
    return p


def _value(v):
    if v in ("", None):
        return None
    try:
        return float(v)
    except ValueError:
        return v  # e.g. the nonlinear residual history "0.1;0.002"


def read_statistics(directory, filename="statistics.csv"):
    """All rows of statistics.csv (or another table of the run, e.g.
    tracers.csv) as dicts of floats (empty cells: None; text cells stay
    text)."""
    with open(os.path.join(directory, filename)) as f:
        rows = list(csv.DictReader(f))
    return [{k: _value(v) for k, v in r.items()} for r in rows]


def evaluate(expr, rows, settings=None, modules=None):
    """Evaluate the Python expression @p expr over the rows of a run's
    statistics: rows, first, last, col(name) (one column, rows without it
    left out), s (settings; numbers where they parse), math and @p modules.
    Used for the error of a study run and of an extreme case."""
    import math

    def number(v):
        try:
            return float(v) if any(c in v for c in ".eE") else int(v)
        except ValueError:
            return v

    def col(name):
        return [r[name] for r in rows if r.get(name) is not None]
    names = dict(modules or {})
    names.update(rows=rows, first=rows[0], last=rows[-1], col=col, math=math,
                 s={k: number(v) for k, v in (settings or {}).items()}, abs=abs, max=max,
                 min=min, sum=sum, len=len, all=all, any=any, __builtins__={})
    # One namespace (globals), so that generator expressions see the names.
    return float(eval(expr, names))

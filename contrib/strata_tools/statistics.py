"""The tables a run writes (statistics.csv, tracers.csv, ...) and the
tables a study writes.

  read(directory, name)           rows as dicts of numbers
  value(text), number(text)       one cell as a number
  column(rows, name), columns(rows), by_step(rows)
  evaluate(expr, rows, ...)       an expression over a run's rows
  write_csv(path, rows), write_markdown(path, header, lines)
"""

import csv
import math
import os


def value(text):
    """A cell as a float; None for an empty cell; text that is not a number
    stays text (e.g. the nonlinear residual history "0.1;0.002")."""
    if text in ("", None):
        return None
    try:
        return float(text)
    except (TypeError, ValueError):
        return text


def number(v):
    """A cell (text or already converted) as a float; NaN for an empty
    cell or text, so that it fits a numpy array."""
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def read(directory, name="statistics.csv", raw=False):
    """All rows of the table @p name in a run's output @p directory, as
    dicts: cells converted by value(), or with @p raw the text as written
    (to compare runs digit for digit)."""
    with open(os.path.join(directory, name), newline="") as f:
        rows = list(csv.DictReader(f))
    if raw:
        return rows
    return [{k: value(v) for k, v in r.items()} for r in rows]


def column(rows, name):
    """One column as a list; rows without a value in it are left out."""
    return [r[name] for r in rows if r.get(name) is not None]


def columns(rows):
    """Every column as a list of floats, one entry per row (NaN where the
    cell is empty or text): numpy.array(columns(rows)["time"])."""
    names = []
    for r in rows:
        names += [k for k in r if k not in names]
    return {k: [number(r.get(k)) for r in rows] for k in names}


def by_step(rows):
    """The rows by their step number."""
    return {int(number(r["step"])): r for r in rows}


def evaluate(expr, rows, settings=None, modules=None):
    """Evaluate the Python expression @p expr over the rows of a run's
    statistics: rows, first, last, col(name) (column()), s (@p settings;
    numbers where they parse), series(v) (the numbers of a ';'-separated
    history such as nonlinear_history), falling(v) (whether they decrease
    strictly), math and @p modules (name: module), with abs, max, min, sum,
    len, all, any. Used for the error of a study run and the checks of an
    extreme case."""

    def setting(v):
        try:
            return float(v) if any(c in v for c in ".eE") else int(v)
        except ValueError:
            return v

    def series(v):
        return [float(x) for x in str(v).split(";") if x.strip()]

    def falling(v):
        x = series(v)
        return all(a > b for a, b in zip(x, x[1:]))

    names = dict(modules or {})
    names.update(rows=rows, first=rows[0], last=rows[-1], col=lambda n: column(rows, n),
                 series=series, falling=falling,
                 math=math, s={k: setting(v) for k, v in (settings or {}).items()}, abs=abs,
                 max=max, min=min, sum=sum, len=len, all=all, any=any, __builtins__={})
    # One namespace (globals), so that generator expressions see the names.
    return float(eval(expr, names))


def write_csv(path, rows, fieldnames=None):
    """Write dicts as a CSV table; the columns are @p fieldnames, or the
    keys of the rows in the order they first appear."""
    if fieldnames is None:
        fieldnames = []
        for r in rows:
            fieldnames += [k for k in r if k not in fieldnames]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fieldnames)
        w.writeheader()
        w.writerows(rows)


def markdown(header, lines):
    """A Markdown table as text: the @p header cells, then one row per
    entry of @p lines (each a sequence of cells, formatted already)."""
    text = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    text += ["| " + " | ".join(str(c) for c in cells) + " |" for cells in lines]
    return "\n".join(text) + "\n"


def write_markdown(path, header, lines):
    """Write markdown(header, lines) to @p path."""
    with open(path, "w") as f:
        f.write(markdown(header, lines))

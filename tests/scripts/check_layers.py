#!/usr/bin/env python3
"""The layers of doc/architecture.md hold: a module includes only the modules
listed before it in the table of modules there (and itself).

The order is read from the document itself (the first column of the table
under '# Architecture': `core`, `mesh`, ...), so that changing the order is a
change of the documentation that this test then enforces. Every folder of
include/strata/ and source/ must be a listed module; top-level files
(simulator, parameters, main) may include anything.

  check_layers.py --root REPOSITORY
  check_layers.py --self-test     # the checker finds what it must, on examples
"""

import argparse
import os
import re
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s*<strata/([a-z_]+)/')


def module_order(architecture):
    """The modules in the order of the table of doc/architecture.md."""
    order = []
    in_table = False
    with open(architecture) as f:
        for line in f:
            if line.startswith("| module"):
                in_table = True
                continue
            if in_table:
                if not line.startswith("|"):
                    break
                m = re.match(r"\|\s*`([a-z_]+)`\s*\|", line)
                if m:
                    order.append(m.group(1))
    return order


def check(root):
    """The list of problems of the tree at @p root (empty when the layers hold)."""
    order = module_order(os.path.join(root, "doc", "architecture.md"))
    if not order:
        return ["no table of modules found in doc/architecture.md"], order
    rank = {m: i for i, m in enumerate(order)}
    problems = []
    for top in ("include/strata", "source"):
        base = os.path.join(root, top)
        for module in sorted(os.listdir(base)):
            folder = os.path.join(base, module)
            if not os.path.isdir(folder):
                continue
            if module not in rank:
                problems.append("%s/%s is not a module of doc/architecture.md" % (top, module))
                continue
            for name in sorted(os.listdir(folder)):
                path = os.path.join(folder, name)
                with open(path) as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        used = m.group(1)
                        if used not in rank:
                            problems.append("%s:%d includes <strata/%s/...>, not a module"
                                            % (os.path.relpath(path, root), number, used))
                        elif rank[used] > rank[module]:
                            problems.append("%s:%d: module '%s' includes '%s', which comes after it"
                                            % (os.path.relpath(path, root), number, module, used))
    return problems, order


def self_test():
    """A tree with modules a < b: b may include a, a must not include b, an
    unlisted folder and an unknown module are problems."""
    cases = [
        ({"source/b/y.cc": "#include <strata/a/x.h>\n"}, 0),
        ({"source/a/x.cc": "#include <strata/b/y.h>\n"}, 1),
        ({"include/strata/a/x.h": "  #  include <strata/b/y.h>\n"}, 1),
        ({"source/c/z.cc": "\n"}, 1),
        ({"source/a/x.cc": "#include <strata/nowhere/q.h>\n"}, 1),
        ({"source/simulator.cc": "#include <strata/b/y.h>\n"}, 0),
    ]
    failures = 0
    for files, expected in cases:
        with tempfile.TemporaryDirectory() as root:
            os.makedirs(os.path.join(root, "doc"))
            with open(os.path.join(root, "doc", "architecture.md"), "w") as f:
                f.write("# Architecture\n\n| module | does |\n|---|---|\n"
                        "| `a` | first |\n| `b` | second |\n\ntext\n")
            for folder in ("include/strata/a", "include/strata/b", "source/a", "source/b"):
                os.makedirs(os.path.join(root, folder))
            for name, text in files.items():
                os.makedirs(os.path.dirname(os.path.join(root, name)), exist_ok=True)
                with open(os.path.join(root, name), "w") as f:
                    f.write(text)
            problems, _ = check(root)
            ok = len(problems) == expected
            failures += not ok
            print("%s %s: %d problem(s), expected %d %s"
                  % ("ok  " if ok else "FAIL", list(files), len(problems), expected, problems))
    return 1 if failures else 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root")
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        return self_test()
    if not a.root:
        ap.error("--root or --self-test is required")
    problems, order = check(a.root)
    if order:
        print("documented order: " + " < ".join(order))
    for p in problems:
        print("FAIL: " + p)
    print("%d problem(s)" % len(problems))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Every C++ file of the repository (include/, source/, tests/unit/) is
formatted as the repository's .clang-format says.

The formatting depends on clang-format's version; the files are formatted
with clang-format 14 (Debian 12's). With another major version the check is
skipped (exit status 77, which ctest reports as skipped), and without
clang-format it fails, saying what to install.

  check_format.py --root REPOSITORY [--clang-format PROGRAM]
  (to format: clang-format -i --style=file FILES, from the repository root)
"""

import argparse
import os
import re
import shutil
import subprocess
import sys

VERSION = 14
SKIP = 77


def cpp_files(root):
    files = []
    for top in ("include", "source", os.path.join("tests", "unit")):
        for folder, _, names in os.walk(os.path.join(root, top)):
            files += [os.path.join(folder, n) for n in names if n.endswith((".h", ".cc"))]
    return sorted(files)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", required=True)
    ap.add_argument("--clang-format", default="clang-format")
    a = ap.parse_args()
    program = shutil.which(a.clang_format)
    if not program:
        print("FAIL: %s not found; install it (Debian: apt-get install clang-format)"
              % a.clang_format)
        return 1
    version = subprocess.run([program, "--version"], capture_output=True, text=True).stdout
    m = re.search(r"version (\d+)\.", version)
    if not m or int(m.group(1)) != VERSION:
        print("SKIP: the files are formatted with clang-format %d; this is %s"
              % (VERSION, version.strip()))
        return SKIP
    files = cpp_files(a.root)
    # One clang-format for all files (its start-up, once per file, took 20 s
    # of the 22 s this check took); it names each violation's file.
    p = subprocess.run([program, "--dry-run", "--Werror", "--style=file"] + files,
                       cwd=a.root, capture_output=True, text=True)
    named = set(m.group(1) for m in re.finditer(
        r"^(.+?):\d+:\d+: error: code should be clang-formatted", p.stderr, re.M))
    unformatted = sorted(os.path.relpath(f, a.root) for f in files if f in named)
    if p.returncode != 0 and not unformatted:
        print("FAIL: clang-format failed: " + p.stderr.strip()[:2000])
        return 1
    for f in unformatted:
        print("FAIL: %s is not formatted as .clang-format says" % f)
    print("%d of %d files formatted" % (len(files) - len(unformatted), len(files)))
    if unformatted:
        print("format them with: clang-format -i --style=file " + " ".join(unformatted))
    return 1 if unformatted else 0


if __name__ == "__main__":
    sys.exit(main())

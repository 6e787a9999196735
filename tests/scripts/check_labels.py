#!/usr/bin/env python3
"""Every test carries the label 'fast' (the default suite, `ctest -LE
validation`) or 'validation' (the long runs), never neither: a test with
neither would run in the default suite without being meant for it. Reads
the test list of the build folder from `ctest --show-only=json-v1`."""

import argparse
import json
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True, help="the build folder (ctest's)")
    ap.add_argument("--ctest", default="ctest")
    a = ap.parse_args()
    listing = subprocess.run([a.ctest, "--show-only=json-v1"], cwd=a.build,
                             capture_output=True, text=True, check=True)
    tests = json.loads(listing.stdout)["tests"]
    problems = []
    for test in tests:
        labels = []
        for p in test.get("properties", []):
            if p["name"] == "LABELS":
                labels = p["value"]
        if ("fast" in labels) == ("validation" in labels):
            problems.append("%s: labels %s (needs exactly one of 'fast' and 'validation')"
                            % (test["name"], labels))
    for p in problems:
        print("FAIL " + p)
    print("%d test(s), %d without exactly one of 'fast' and 'validation'"
          % (len(tests), len(problems)))
    return 1 if problems or not tests else 0


if __name__ == "__main__":
    sys.exit(main())

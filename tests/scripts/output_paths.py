#!/usr/bin/env python3
"""Every path a run writes is checked before the first solve, and a file
operation that fails later stops the run with one message.

Before the run (exit status 2, one message from rank 0 naming 'Output
directory', the path and what is wrong, nothing computed, no file of the
output directory changed):
  - fields/ is a regular file,
  - statistics.csv is a folder,
  - checkpoints/ is a regular file.
During the run (exit status 3, one 'the run stopped' message naming the
folder, no 'internal error'): fields/ is replaced by a regular file after
the first step.

  output_paths.py --strata build/strata --prm P [--np 2] --set ...
"""

import argparse
import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(__file__))
import strata_run  # noqa: E402

NOISE = ("internal error", "Traceback", "Stacktrace", "MPI_ABORT", "terminate called",
         "filesystem error")


def checksums(folder):
    result = {}
    for root, dirs, files in os.walk(folder):
        for name in dirs + files:
            path = os.path.join(root, name)
            if os.path.isfile(path):
                with open(path, "rb") as f:
                    result[os.path.relpath(path, folder)] = hashlib.sha1(f.read()).hexdigest()
            else:
                result[os.path.relpath(path, folder)] = "folder"
    return result


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--strata", required=True)
    ap.add_argument("--prm", required=True)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    failures = []
    tmp = tempfile.mkdtemp()
    try:
        cases = [
            ("fields is a regular file", "fields", "file",
             ["'Output directory'", "fields' is a regular file, expected a folder"]),
            ("statistics.csv is a folder", "statistics.csv", "folder",
             ["'Output directory'", "statistics.csv' is a folder, expected a file"]),
            ("checkpoints is a regular file", "checkpoints", "file",
             ["'Output directory'", "checkpoints' is a regular file, expected a folder"]),
        ]
        for name, path, kind, expected in cases:
            out = os.path.join(tmp, path.replace(".", "_"))
            os.makedirs(out)
            target = os.path.join(out, path)
            if kind == "file":
                with open(target, "w") as f:
                    f.write("not a folder\n")
            else:
                os.makedirs(target)
            before = checksums(out)
            t0 = time.time()
            r = strata_run.run(a.strata, a.prm, a.np, a.mpiexec,
                               a.set + ["Output directory=" + out], check=False)
            elapsed = time.time() - t0
            text = r.stdout + r.stderr
            problems = []
            if r.returncode != 2:
                problems.append("exit status %d, expected 2" % r.returncode)
            for e in expected:
                if e not in r.stderr:
                    problems.append("message lacks %r" % e)
            if r.stderr.count("strata: error:") != 1:
                problems.append("%d messages, expected 1" % r.stderr.count("strata: error:"))
            for noise in NOISE:
                if noise in text:
                    problems.append("output has %r" % noise)
            if "step    0" in r.stdout:
                problems.append("a step was computed before the check")
            after = checksums(out)
            if after != before:
                changed = sorted(k for k in set(before) | set(after)
                                 if before.get(k) != after.get(k))
                problems.append("the output directory changed: %s%s"
                                % (", ".join(changed[:5]), ", ..." if len(changed) > 5 else ""))
            print("%s %s: exit %d in %.1f s: %s" % ("ok  " if not problems else "FAIL", name,
                  r.returncode, elapsed, (r.stderr.strip().splitlines() or [""])[-1][:300]))
            failures += ["%s: %s" % (name, p) for p in problems]

        # A folder that becomes a file during the run.
        out = os.path.join(tmp, "later")
        cmd = strata_run.command(a.strata, a.prm, a.np, a.mpiexec,
                                 a.set + ["Output directory=" + out])
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             env=strata_run.environment())
        fields = os.path.join(out, "fields")
        t0 = time.time()
        while not os.path.exists(os.path.join(out, "solution.pvd")):
            if p.poll() is not None or time.time() - t0 > 120:
                break
            time.sleep(0.02)
        shutil.rmtree(fields, ignore_errors=True)
        with open(fields, "w") as f:
            f.write("in the way\n")
        stdout, stderr = p.communicate(timeout=300)
        text = stdout + stderr
        problems = []
        if p.returncode != 3:
            problems.append("exit status %d, expected 3" % p.returncode)
        if text.count("the run stopped") != 1:
            problems.append("'the run stopped' appears %d times, expected once"
                            % text.count("the run stopped"))
        if "fields" not in stderr:
            problems.append("the message does not name the folder")
        for noise in NOISE:
            if noise in text:
                problems.append("output has %r" % noise)
        print("%s fields replaced by a file during the run: exit %d: %s"
              % ("ok  " if not problems else "FAIL", p.returncode,
                 (stderr.strip().splitlines() or [""])[-1][:300]))
        failures += ["during the run: " + x for x in problems]
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    for f in failures:
        print("FAIL: " + f)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

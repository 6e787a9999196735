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

import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, folders, options, run  # noqa: E402

NOISE = ("internal error", "Traceback", "Stacktrace", "MPI_ABORT", "terminate called",
         "filesystem error")


def main():
    ap = options.parser(__doc__)
    a = ap.parse_args()
    strata = run.Strata.from_args(a)
    c = checks.Checks()
    with folders.work() as tmp:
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
            before = folders.checksums(out)
            t0 = time.time()
            r = strata.run(["Output directory=" + out], check=False)
            elapsed = time.time() - t0
            problems = checks.stop_problems(r, 2, expected, NOISE)
            if "step    0" in r.stdout:
                problems.append("a step was computed before the check")
            changed = folders.changed(before, folders.checksums(out))
            if changed:
                problems.append("the output directory changed: %s%s"
                                % (", ".join(changed[:5]), ", ..." if len(changed) > 5 else ""))
            print("%s %s: exit %d in %.1f s: %s" % ("ok  " if not problems else "FAIL", name,
                  r.returncode, elapsed, (r.stderr.strip().splitlines() or [""])[-1][:300]))
            c.extend("%s: %s" % (name, p) for p in problems)

        # A folder that becomes a file during the run.
        out = os.path.join(tmp, "later")
        p = strata.start(["Output directory=" + out], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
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
        c.extend("during the run: " + x for x in problems)
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

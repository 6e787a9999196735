#!/usr/bin/env python3
"""contrib/setup.sh refuses a build folder configured for another checkout
(STRATA_BUILD_DIR pointing at another clone's build would build and run
that clone's sources): exit status non-zero, a message naming both source
folders, and nothing built there."""

import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import ROOT, checks, options  # noqa: E402


def main():
    # The arguments every script test gets; unused here.
    options.parser(__doc__, strata=None, prm=None, sets=False).parse_args()
    c = checks.Checks()
    with tempfile.TemporaryDirectory() as tmp:
        other = os.path.join(tmp, "other-checkout")
        build = os.path.join(tmp, "build")
        os.makedirs(other)
        os.makedirs(build)
        with open(os.path.join(build, "CMakeCache.txt"), "w") as f:
            f.write("# a cache of another checkout\n"
                    "CMAKE_HOME_DIRECTORY:INTERNAL=%s\n"
                    "strata_SOURCE_DIR:STATIC=%s\n" % (other, other))
        env = dict(os.environ, STRATA_BUILD_DIR=build, STRATA_SETUP_SKIP_PACKAGES="1")
        p = subprocess.run(["bash", os.path.join(ROOT, "contrib", "setup.sh")],
                           capture_output=True, text=True, env=env, timeout=300)
        print(p.stdout + p.stderr)
        conditions = [
            (p.returncode != 0, "exit status %d (non-zero)" % p.returncode),
            (other in p.stderr, "the message names the other checkout %s" % other),
            (os.path.realpath(ROOT) in p.stderr,
             "the message names this checkout %s" % os.path.realpath(ROOT)),
            ("STRATA_BUILD_DIR" in p.stderr, "the message says what to change"),
            (sorted(os.listdir(build)) == ["CMakeCache.txt"], "nothing was built there"),
        ]
        for ok, what in conditions:
            c.check(ok, what)
    return c.finish()


if __name__ == "__main__":
    sys.exit(main())

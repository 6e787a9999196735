#!/usr/bin/env bash
# Set up Strata on Debian 12 and run it:
#
#   contrib/setup.sh          install what is missing, build (Release), run
#                             the default scene and say where its output is
#   contrib/setup.sh --test   install and build the same way, then run the
#                             test suite with ctest (the fast default label
#                             set; long validation runs are not included)
#
# Idempotent: packages already installed are not reinstalled, an existing
# build is reused (ccache makes fresh clones cheap), so a second call only
# runs the scene or the tests. Run as root or as a user with sudo.
#
# Environment: STRATA_BUILD_DIR builds elsewhere than build/ (a folder
# configured for another checkout is refused); STRATA_SETUP_SKIP_PACKAGES=1
# skips the package step (for the tests of this script).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd -P)
build=${STRATA_BUILD_DIR:-$root/build}

# 0. A build folder configured for other sources would build and run those.
if [ -f "$build/CMakeCache.txt" ]; then
  configured=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt")
  if [ -n "$configured" ] && [ "$(realpath -m "$configured")" != "$root" ]; then
    echo "setup.sh: the build folder $build was configured for the sources in" >&2
    echo "          $configured, not for this checkout ($root);" >&2
    echo "          building there would build and run those sources. Point" >&2
    echo "          STRATA_BUILD_DIR at a new folder (or unset it for $root/build)." >&2
    exit 2
  fi
fi
jobs=$(nproc 2>/dev/null || echo 2)
mode=run
case "${1:-}" in
  "") ;;
  --test) mode=test ;;
  -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
  *) echo "setup.sh: unknown argument '$1' (use --test, or nothing)" >&2; exit 2 ;;
esac

# 1. Debian packages: deal.II 9.4 with MPI, p4est, Trilinos and muparser; the
#    build tools and clang-format (the suite checks the formatting);
#    python3 with numpy, matplotlib and VTK for tests and plots.
packages=(libdeal.ii-dev openmpi-bin cmake make g++ ccache clang-format
          python3 python3-numpy python3-matplotlib python3-vtk9)
missing=()
[ "${STRATA_SETUP_SKIP_PACKAGES:-0}" = 1 ] && packages=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup.sh: installing ${missing[*]}"
  if [ "$(id -u)" -eq 0 ]; then sudo=""; elif command -v sudo >/dev/null; then sudo=sudo
  else echo "setup.sh: need root or sudo to install ${missing[*]}" >&2; exit 1; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

# 2. Configure (once) and build: one progress line (a line per 10% when the
#    output is not a terminal), the compiler's warnings in full, and on a
#    failure the first error in full; everything is in $build/build.log.
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
log=$build/build.log
progress() {
  local line percent shown=-10 terminal=0
  : >"$log"
  while IFS= read -r line; do
    if [[ $line =~ ^\[\ *([0-9]+)%\]\ (Building|Linking) ]]; then
      percent=${BASH_REMATCH[1]}
      if [ -t 1 ]; then
        printf '\rsetup.sh: building %3d%%' "$percent"
        terminal=1
      elif [ $((percent - shown)) -ge 10 ]; then
        echo "setup.sh: building $percent%"
        shown=$percent
      fi
    elif [[ ! $line =~ ^(\[\ *[0-9]+%\]\ )?(Consolidate|Scanning|Built\ target) ]]; then
      printf '%s\n' "$line" >>"$log"
    fi
  done
  if [ "$terminal" = 1 ]; then printf '\n'; fi
}
set +e
cmake --build "$build" -- -j"$jobs" 2>&1 | progress
status=${PIPESTATUS[0]}
set -e
if [ "$status" -ne 0 ] || [ ! -x "$build/strata" ]; then
  first=$(grep -n -m1 -E 'error:|Error [0-9]+' "$log" | cut -d: -f1 || true)
  if [ -n "$first" ]; then
    # The first error with the lines gcc adds to it (context, notes).
    start=$(( first > 3 ? first - 3 : 1 ))
    sed -n "${start},$((first + 30))p" "$log" >&2
  fi
  echo "setup.sh: the build failed (the whole output is in $log)" >&2
  exit 1
fi
if grep -q 'warning:' "$log"; then
  cat "$log"
  echo "setup.sh: the build printed $(grep -c 'warning:' "$log") warning(s) (above; also in $log)"
  # CI sets this (.ci/run): a warning fails the build there, so that new
  # ones are fixed when they appear (ccache replays them on cached builds).
  if [ "${STRATA_WARNINGS_ARE_ERRORS:-0}" = 1 ]; then
    echo "setup.sh: STRATA_WARNINGS_ARE_ERRORS=1: failing on the warnings above" >&2
    exit 1
  fi
fi

# 3. Run.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if [ "$mode" = test ]; then
  cd "$build"
  # The default suite (every test labelled 'fast'; 'validation' is left
  # out), with its wall and CPU time: the CPU seconds of every process the
  # tests ran (getrusage of the waited-for children), to keep it cheap.
  exec python3 -c '
import re, resource, subprocess, sys, time
jobs = sys.argv[1]
listing = subprocess.run(["ctest", "-N", "-LE", "validation"], capture_output=True, text=True)
n = re.search(r"Total Tests: *([0-9]+)", listing.stdout)
before = resource.getrusage(resource.RUSAGE_CHILDREN)
start = time.monotonic()
status = subprocess.call(["ctest", "-LE", "validation", "-j" + jobs, "--output-on-failure"])
wall = time.monotonic() - start
after = resource.getrusage(resource.RUSAGE_CHILDREN)
cpu = after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime
print("setup.sh: default suite: %s tests, %.0f s wall, %.0f s CPU"
      % (n.group(1) if n else "?", wall, cpu))
sys.exit(status)' "$jobs"
fi
cd "$root"
if [ "$jobs" -ge 2 ]; then
  mpiexec -n 2 "$build/strata" prm/sinking-block.prm
else
  "$build/strata" prm/sinking-block.prm
fi
echo "setup.sh: the default scene wrote its output to $root/output/sinking-block/"
echo "          (open solution.pvd in ParaView; statistics.csv has one row per step)"

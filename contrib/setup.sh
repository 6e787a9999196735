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
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${STRATA_BUILD_DIR:-$root/build}
jobs=$(nproc 2>/dev/null || echo 2)
mode=run
case "${1:-}" in
  "") ;;
  --test) mode=test ;;
  -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
  *) echo "setup.sh: unknown argument '$1' (use --test, or nothing)" >&2; exit 2 ;;
esac

# 1. Debian packages: deal.II 9.4 with MPI, p4est, Trilinos and muparser; the
#    build tools; python3 with numpy, matplotlib and VTK for tests and plots.
packages=(libdeal.ii-dev openmpi-bin cmake make g++ ccache
          python3 python3-numpy python3-matplotlib python3-vtk9)
missing=()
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

# 2. Configure (once) and build.
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" -- -j"$jobs" 2>&1 | grep -vE '^\[ *[0-9]+%\]|^(Consolidate|Scanning|Built target)' || true
[ -x "$build/strata" ] || { echo "setup.sh: the build failed" >&2; exit 1; }

# 3. Run.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if [ "$mode" = test ]; then
  cd "$build"
  exec ctest -LE validation -j"$jobs" --output-on-failure
fi
cd "$root"
if [ "$jobs" -ge 2 ]; then
  mpiexec -n 2 "$build/strata" prm/sinking-block.prm
else
  "$build/strata" prm/sinking-block.prm
fi
echo "setup.sh: the default scene wrote its output to $root/output/sinking-block/"
echo "          (open solution.pvd in ParaView; statistics.csv has one row per step)"

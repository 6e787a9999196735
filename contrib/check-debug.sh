#!/usr/bin/env bash
# A Debug build of Strata against deal.II's debug library (libdeal.ii.g.so,
# part of Debian's libdeal.ii-dev), so that deal.II's internal assertions
# (index ranges, matching sizes, valid iterators, ...) run on our code: the
# unit tests and four small scenes (2D particles with plasticity and
# elasticity on 2 ranks, 2D temperature, 3D Q2 with particles, 3D moving
# particles with elastic stress on 2 ranks).
#
# Run before landing changes that touch the numerics (it is not in CI: a
# debug build costs about as much as the Release build and the suite
# together). Usage:
#
#   contrib/check-debug.sh            # builds in build-debug/, then runs
#   STRATA_DEBUG_BUILD_DIR=/path contrib/check-debug.sh
#
# Exit status 0 only if the build, every unit test and every scene pass.
# An assertion prints deal.II's "An error occurred in line <N> of file ..."
# with a stack trace, and the scene fails.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${STRATA_DEBUG_BUILD_DIR:-$root/build-debug}
jobs=$(nproc 2>/dev/null || echo 2)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug >/dev/null
fi
echo "check-debug: building in $build (Debug, deal.II's debug library)"
cmake --build "$build" -- -j"$jobs" >"$build/build.log" 2>&1 || {
  grep -m1 -B3 -A20 'error:' "$build/build.log" >&2 || tail -30 "$build/build.log" >&2
  echo "check-debug: the build failed (see $build/build.log)" >&2
  exit 1
}

failed=0
echo "check-debug: unit tests"
(cd "$build" && ctest -L unit -j"$jobs" --output-on-failure) || failed=1

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
scene() {
  local name=$1 np=$2
  shift 2
  local start=$SECONDS
  if mpiexec -n "$np" --oversubscribe "$build/strata" "$@" \
       --set "Output directory=$out/$name" --set "Output/Write fields=false" \
       >"$out/$name.log" 2>&1; then
    echo "check-debug: ok   $name ($((SECONDS - start)) s)"
  else
    echo "check-debug: FAIL $name; its output:" >&2
    tail -40 "$out/$name.log" >&2
    failed=1
  fi
}
cd "$root"
# Particles, plasticity, elasticity, moving faces, repartitioning, 2 ranks.
scene extension 2 prm/extension.prm --set "Geometry/Global refinement=3" \
  --set "Time/Maximum number of steps=3" --set "Particles/Repartition interval=2"
# Temperature with SUPG and the heat flux.
scene blankenbach 1 prm/blankenbach-1a.prm --set "Geometry/Global refinement=3" \
  --set "Time/Maximum number of steps=3"
# 3D, Q2-P1disc, particles with fitted weights (quadratic moments: 27
# particles per cell suffice; the default bicubic needs 64 in 3D).
scene manufactured-3d 1 prm/benchmarks/manufactured-3d.prm \
  --set "Geometry/Global refinement=1" --set "Particles/Particles per cell=27" \
  --set "Particles/Weights=quadratic"
# 3D particles moving (RK2 stage points across cell and rank boundaries)
# with a rotating elastic stress, 2 ranks.
scene jaumann-3d 2 prm/jaumann-rotation-3d.prm --set "Time/Maximum number of steps=5"

if [ "$failed" = 0 ]; then
  echo "check-debug: all passed"
else
  echo "check-debug: failures above" >&2
fi
exit "$failed"

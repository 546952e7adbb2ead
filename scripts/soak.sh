#!/usr/bin/env bash
# Builds the soak program (tests/soak) in ./build-soak (Release, with the OMPL plugin when it
# builds) and runs it.
#
#   scripts/soak.sh [PAIRS] [csc3d_soak options...]
#
# PAIRS: number of random pairs (default 100000, about a minute on this machine; the full soak
# is 1000000). Further options go to csc3d_soak: --seed S, --no-ompl, --examples K,
# --tolerate NAME (see tests/soak/soak.cpp). Exits non-zero when any check fails.
#
# Environment: JOBS (build parallelism, default 2), CSC3D_WITH_OMPL (ON/OFF, default ON).
set -euo pipefail
cd "$(dirname "$0")/.."

pairs=${1:-100000}
shift || true
if ! [[ "$pairs" =~ ^[0-9]+$ ]]; then
  echo "usage: scripts/soak.sh [PAIRS] [--seed S] [--no-ompl] [--examples K] [--tolerate NAME]" >&2
  exit 2
fi
jobs=${JOBS:-2}
build=build-soak

scripts/install-deps.sh
mkdir -p "$build"
(cd tests/soak && cmake --preset soak -DCSC3D_WITH_OMPL="${CSC3D_WITH_OMPL:-ON}") >"$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j"$jobs" --target csc3d_soak >"$build/build.log" 2>&1 ||
  { cat "$build/build.log" >&2; exit 1; }
exec "$build/bin/csc3d_soak" --pairs "$pairs" "$@"

#!/usr/bin/env bash
# Checks csc3d against another OMPL release, built from its source tree:
#
#   scripts/check-ompl.sh OMPL_SOURCE_DIR [WORK_DIR]
#
# Installs the Debian packages it needs when they are missing (those of install-deps.sh, and the
# compiled Boost libraries OMPL's own build links), builds OMPL_SOURCE_DIR in WORK_DIR/build
# (Release; its tests, demos, Python bindings, VAMP and registration off) and installs it into
# WORK_DIR/prefix, then configures csc3d in WORK_DIR/csc3d-build with ompl_DIR set to that prefix
# (so that Debian's OMPL in /usr cannot be picked up instead), builds it and runs the whole test
# suite.
# Fails when the OMPL that CMake found, or the libompl the test programs load, is not the one
# built. WORK_DIR defaults to build-ompl-<version> in the repository; the OMPL build in it is
# reused when it exists (delete WORK_DIR to start again). Prints the time of each step and, at
# the end, the version found, the test counts and any test that was skipped.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: $0 OMPL_SOURCE_DIR [WORK_DIR]" >&2
  exit 2
fi
src="$(cd "$1" && pwd)"
if [ ! -f "$src/CMakeLists.txt" ]; then
  echo "check-ompl: $src is not an OMPL source tree (no CMakeLists.txt)" >&2
  exit 2
fi
version="$(sed -n 's/^project(ompl VERSION \([0-9][0-9.]*\).*/\1/p' "$src/CMakeLists.txt" | head -n 1)"
if [ -z "$version" ]; then
  echo "check-ompl: no 'project(ompl VERSION ...)' in $src/CMakeLists.txt" >&2
  exit 2
fi
work="${2:-$repo/build-ompl-$version}"
mkdir -p "$work"
work="$(cd "$work" && pwd)"
jobs="$(nproc)"
log="$work/check.log"
: >"$log"
echo "check-ompl: OMPL $version from $src, work directory $work (log: $log)"

# step NAME COMMAND...: runs a step, its output to the log, and prints how long it took.
step() {
  local name="$1" t0=$SECONDS
  shift
  echo "== $name" >>"$log"
  if ! "$@" >>"$log" 2>&1; then
    echo "check-ompl: $name failed after $((SECONDS - t0)) s; the end of $log:" >&2
    tail -n 40 "$log" >&2
    exit 1
  fi
  printf 'check-ompl: %-28s %5d s\n' "$name" $((SECONDS - t0))
}

# --- packages --------------------------------------------------------------------------------
"$repo/scripts/install-deps.sh"
packages=(libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libboost-program-options-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -ne 0 ]; then
  echo "check-ompl: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi

# --- OMPL ------------------------------------------------------------------------------------
prefix="$work/prefix"
# The option names of 1.6 and 1.7 (OMPL_BUILD_PYBINDINGS, OMPL_BUILD_PYTESTS) and of 2.0
# (OMPL_BUILD_PYTHON_BINDINGS, OMPL_BUILD_VAMP): each release ignores the others'.
step "configure OMPL $version" cmake -S "$src" -B "$work/build" --no-warn-unused-cli \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DOMPL_BUILD_TESTS=OFF -DOMPL_BUILD_DEMOS=OFF \
  -DOMPL_BUILD_PYBINDINGS=OFF -DOMPL_BUILD_PYTESTS=OFF -DOMPL_BUILD_PYTHON_BINDINGS=OFF \
  -DOMPL_BUILD_VAMP=OFF -DOMPL_REGISTRATION=OFF
t_ompl=$SECONDS
step "build OMPL $version" cmake --build "$work/build" -j"$jobs"
step "install OMPL $version" cmake --install "$work/build"
t_ompl=$((SECONDS - t_ompl))
config="$(find "$prefix" -name omplConfig.cmake -print -quit)"
if [ -z "$config" ]; then
  echo "check-ompl: no omplConfig.cmake installed under $prefix" >&2
  exit 1
fi
ompl_dir="$(dirname "$config")"

# --- csc3d against it ------------------------------------------------------------------------
build="$work/csc3d-build"
t_csc3d=$SECONDS
step "configure csc3d" cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -Dompl_DIR="$ompl_dir" -DCMAKE_PREFIX_PATH="$prefix"
found_dir="$(sed -n 's/^ompl_DIR:[A-Z]*=//p' "$build/CMakeCache.txt")"
found="$(sed -n 's/^-- csc3d::ompl: OMPL \([^ ]*\) from .*/\1/p' "$log" | tail -n 1)"
echo "check-ompl: CMake found OMPL ${found:-(none)} in ${found_dir:-(none)}"
if [ "$found" != "$version" ] || [ "$found_dir" != "$ompl_dir" ]; then
  echo "check-ompl: expected OMPL $version in $ompl_dir" >&2
  exit 1
fi
step "build csc3d" cmake --build "$build" -j"$jobs"
t_csc3d=$((SECONDS - t_csc3d))
# the test programs load the libompl of the prefix, not /usr's
for program in "$build"/tests/ompl/test_ompl "$build"/bin/csc3d; do
  [ -x "$program" ] || continue
  loaded="$(ldd "$program" | sed -n 's/.*libompl\.so[^ ]* => \([^ ]*\).*/\1/p' | head -n 1)"
  echo "check-ompl: $(basename "$program") loads ${loaded:-(no libompl)}"
  case "$loaded" in
    "$prefix"/*) ;;
    *) echo "check-ompl: $(basename "$program") does not load the libompl of $prefix" >&2; exit 1 ;;
  esac
done

# --- the test suite --------------------------------------------------------------------------
t_tests=$SECONDS
set +e
ctest --test-dir "$build" --output-on-failure -j"$jobs" >"$work/ctest.log" 2>&1
rc=$?
set -e
t_tests=$((SECONDS - t_tests))
summary="$(grep -E 'tests passed|tests failed' "$work/ctest.log" | tail -n 1)"
headers="$(grep -o 'OMPL headers: [^,]*' "$build/Testing/Temporary/LastTest.log" | head -n 1 || true)"
echo "check-ompl: OMPL $version (${headers:-no version line in the test log}): ${summary:-no ctest summary}"
# skipped tests, and tests that did not run, with ctest's reason
grep -E 'Skipped|\*\*\*Not Run|Disabled' "$work/ctest.log" || true
sed -n '/The following tests did not run:/,/^$/p' "$work/ctest.log"
sed -n '/The following tests FAILED:/,/^$/p' "$work/ctest.log"
echo "check-ompl: times: OMPL build $t_ompl s, csc3d configure and build $t_csc3d s, tests $t_tests s" \
     "(ctest log: $work/ctest.log)"
exit $rc

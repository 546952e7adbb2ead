# Sourced by scripts/sanitize-tests.sh and scripts/tsan-tests.sh: a sanitized test build is
# configured by its preset in CMakePresets.json ("asan", "tsan"): RelWithDebInfo with -g1 (line
# tables: enough for the sanitizers' stack traces, and much faster to compile than full debug
# information) and without NDEBUG, so that the assertions of Eigen, OMPL and the library stay on;
# no benchmarks, demos or Python module.
#
#   sanitized_configure BUILD_DIR PRESET
#       e.g. sanitized_configure build-asan asan (BUILD_DIR is the preset's binaryDir)
#   sanitized_build BUILD_DIR JOBS TARGET...
#       builds those of the targets that BUILD_DIR defines (at least one, or it fails)

sanitized_configure() {
  local build=$1 preset=$2
  mkdir -p "$build"
  cmake --preset "$preset" >"$build/configure.log" 2>&1 ||
    { cat "$build/configure.log" >&2; return 1; }
}

sanitized_build() {
  local build=$1 jobs=$2
  shift 2
  local available targets=() t
  available=$(cmake --build "$build" --target help | sed -n 's/^\.\.\. \([A-Za-z0-9_]*\).*/\1/p')
  for t in "$@"; do
    if grep -qx "$t" <<<"$available"; then targets+=("$t"); fi
  done
  [ ${#targets[@]} -gt 0 ] || { echo "no test targets in $build" >&2; return 1; }
  echo "building ${targets[*]} in $build (-j$jobs)"
  cmake --build "$build" -j"$jobs" --target "${targets[@]}"
}

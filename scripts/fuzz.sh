#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz with Clang (AddressSanitizer, UndefinedBehavior-
# Sanitizer, coverage) in ./build-fuzz and runs each for a bounded time.
#
#   scripts/fuzz.sh [SECONDS] [HARNESS...]
#
# SECONDS: fuzzing time per harness (default 60). HARNESS: solver, arguments, mission (default
# all three). Each harness first replays its seed corpus (tests/fuzz/corpus/NAME) and its
# regression inputs (tests/fuzz/regressions/NAME, inputs that once crashed it), then fuzzes
# with a working corpus in build-fuzz/corpus/NAME that grows from run to run. A crash, a
# sanitizer report, a leak, a timeout (10 s per input) or a failed check saves the input in
# build-fuzz/artifacts/NAME/ and makes the script exit non-zero, and so does a regression input
# that still fails.
#
# Known bugs: while it fuzzes, the script steps over the bugs named in KNOWN_ISSUES below (the
# harnesses read CSC3D_FUZZ_TOLERATE), so that a run does not stop at a bug it already knows;
# their reproducers in tests/fuzz/regressions/ are replayed without that. When such a bug is
# fixed, remove its name here.
#
# Installs what is missing (scripts/install-deps.sh, and Debian's clang and libclang-rt-14-dev).
# Environment: CXX (default clang++), JOBS (build parallelism, default 2).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-60}
shift || true
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: scripts/fuzz.sh [SECONDS] [solver|arguments|mission ...]" >&2
  exit 2
fi
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(solver arguments mission)
for h in "${harnesses[@]}"; do
  case "$h" in solver | arguments | mission) ;; *)
    echo "fuzz.sh: unknown harness '$h' (solver, arguments, mission)" >&2
    exit 2
    ;;
  esac
done

scripts/install-deps.sh
cxx=${CXX:-clang++}
# Debian 12's Clang and its libFuzzer runtime, when missing
if ! command -v "$cxx" >/dev/null || ! compgen -G "/usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a" >/dev/null; then
  echo "fuzz.sh: installing clang libclang-rt-14-dev" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends clang libclang-rt-14-dev
fi
command -v "$cxx" >/dev/null || { echo "fuzz.sh: $cxx not found" >&2; exit 2; }
jobs=${JOBS:-2}
build=build-fuzz

# -O1 -g and no NDEBUG: assertions stay on.
mkdir -p "$build"
cmake --preset fuzz -DCMAKE_CXX_COMPILER="$cxx" >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 1; }
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
echo "fuzz.sh: building ${targets[*]} in $build (-j$jobs)"
cmake --build "$build" -j"$jobs" --target "${targets[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# arc-plane-noise, radius-overflow, subnormal-radius, norm-overflow: tests/fuzz/regressions/solver/
# (README.md there)
# multiline-mission-error, obstacle-radius-overflow: tests/fuzz/regressions/mission/
KNOWN_ISSUES=${KNOWN_ISSUES-}

declare -A maxlen=([solver]=512 [arguments]=2048 [mission]=8192)
status=0
summary=()
for h in "${harnesses[@]}"; do
  bin="$build/fuzz/fuzz_$h"
  seeds="tests/fuzz/corpus/$h"
  regress="tests/fuzz/regressions/$h"
  work="$build/corpus/$h"
  artifacts="$build/artifacts/$h"
  log="$build/logs/$h.log"
  mkdir -p "$work" "$artifacts" "$(dirname "$log")"
  dict=()
  [ -f "tests/fuzz/$h.dict" ] && dict=(-dict="tests/fuzz/$h.dict")

  if [ -d "$regress" ] && [ -n "$(ls -A "$regress")" ]; then
    echo "fuzz.sh: $h: replaying $regress"
    rfail=0
    for f in "$regress"/*; do
      if ! env -u CSC3D_FUZZ_TOLERATE "$bin" -runs=1 "$f" >"$build/logs/$h.regression.$(basename "$f").log" 2>&1; then
        echo "fuzz.sh: $h: regression input $f still fails (log: $build/logs/$h.regression.$(basename "$f").log)"
        rfail=$((rfail + 1))
      fi
    done
    if [ "$rfail" -gt 0 ]; then
      status=1
      summary+=("$h: $rfail regression input(s) still fail (known bugs not fixed yet)")
    fi
  fi

  echo "fuzz.sh: $h: fuzzing for ${seconds} s (log: $log)"
  set +e
  CSC3D_FUZZ_TOLERATE="$KNOWN_ISSUES" "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="${maxlen[$h]}" \
    -artifact_prefix="$artifacts/" -print_final_stats=1 "${dict[@]}" "$work" "$seeds" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || true)
  units=$(find "$work" -type f | wc -l)
  if [ "$rc" -ne 0 ]; then
    status=1
    summary+=("$h: FAILED (exit $rc) after ${execs:-?} runs; input saved in $artifacts/; see $log")
    grep -E 'ERROR|FUZZ_CHECK|runtime error|Test unit written|deadly signal|uncaught exception|terminate' "$log" | head -20 || true
  else
    summary+=("$h: ok, ${execs:-?} runs in ${seconds} s, coverage ${cov:-?} edges, working corpus $units inputs")
  fi
done

echo
echo "fuzz.sh summary:"
for s in "${summary[@]}"; do echo "  $s"; done
exit "$status"

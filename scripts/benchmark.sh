#!/usr/bin/env bash
# Builds the microbenchmarks (Release, in their own build directory) and runs them; each prints
# the Google Benchmark table, then its rows' ratios to OMPL's DubinsStateSpace::distance measured
# in the same run, the targets of the benchmark issue (met or missed, by how much) and the
# growth of its scaling families as a fitted exponent. See benchmarks/RESULTS.md.
#
#   scripts/benchmark.sh [--repetitions N] [--filter REGEX] [--quick] [--out DIR]
#                        [BINARY ...] [-- EXTRA GOOGLE BENCHMARK FLAGS]
#
#   BINARY          bench_solver bench_space bench_world bench_mission bench_planning
#                   bench_families bench_wind bench_city (default: all eight)
#   --repetitions   repetitions of every row, interleaved, medians reported (default 5)
#   --filter        --benchmark_filter, e.g. 'Dubins|PathCheck_500'
#   --quick         a smoke run: one repetition, 0.05 s per row
#   --out DIR       also write DIR/<binary>.txt (what is printed) and DIR/<binary>.json
#
# Environment: CSC3D_BENCH_BUILD_DIR (default build-bench), JOBS (default: nproc).
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=${CSC3D_BENCH_BUILD_DIR:-build-bench}
jobs=${JOBS:-$(nproc)}
repetitions=5
filter=""
quick=0
out=""
binaries=()
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --repetitions) repetitions=$2; shift 2 ;;
    --filter) filter=$2; shift 2 ;;
    --quick) quick=1; shift ;;
    --out) out=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    bench_solver|bench_space|bench_world|bench_mission|bench_planning|bench_families|bench_wind|bench_city) binaries+=("$1"); shift ;;
    *) echo "benchmark.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ ${#binaries[@]} -eq 0 ] && binaries=(bench_solver bench_space bench_world bench_mission bench_planning bench_families bench_wind bench_city)

scripts/install-deps.sh
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
available=$(cmake --build "$build_dir" --target help 2>/dev/null || true)
targets=()
for b in "${binaries[@]}"; do
  if grep -qw "$b" <<<"$available"; then
    targets+=("$b")
  else
    echo "benchmark.sh: $b is not available in this build (its library is not built): skipped" >&2
  fi
done
[ ${#targets[@]} -eq 0 ] && { echo "benchmark.sh: nothing to run" >&2; exit 1; }
cmake --build "$build_dir" -j"$jobs" --target "${targets[@]}"

flags=()
if [ "$quick" -eq 1 ]; then
  flags+=(--benchmark_min_time=0.05)
elif [ "$repetitions" -gt 1 ]; then
  # repetitions of all rows interleaved in random order: on a shared machine whose speed drifts
  # by a fifth within minutes, rows run back to back would see different machines, and the
  # ratios to the Dubins baseline of the same run would carry that drift
  flags+=(--benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true
          --benchmark_enable_random_interleaving=true)
fi
[ -n "$filter" ] && flags+=(--benchmark_filter="$filter")
[ -n "$out" ] && mkdir -p "$out"

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//'), load average $(cut -d' ' -f1-3 /proc/loadavg)"
for b in "${targets[@]}"; do
  echo
  echo "================ $b ${flags[*]} ${extra[*]}"
  if [ -n "$out" ]; then
    "$build_dir/bin/$b" "${flags[@]}" --benchmark_out="$out/$b.json" --benchmark_out_format=json "${extra[@]}" \
      | tee "$out/$b.txt"
  else
    "$build_dir/bin/$b" "${flags[@]}" "${extra[@]}"
  fi
done

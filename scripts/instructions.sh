#!/usr/bin/env bash
# Counts the instructions of bench_workloads' fixed workloads under callgrind, each less its
# start-up (the same workload with N = 0); with --base, those of a second build as well, the
# change, and whether the two builds print the same results. On a shared machine a time drifts
# by a fifth within minutes and a count does not: how benchmarks/RESULTS.md compares two builds
# of the solver.
#
#   scripts/instructions.sh [--build DIR] [--base DIR] [WORKLOAD ...]
#
#   --build DIR   the build to count (default: $CSC3D_BENCH_BUILD_DIR, or build-bench),
#                 configured (Release) and built as scripts/benchmark.sh does
#   --base DIR    a build to compare with, built already and configured alike; for an older
#                 commit REV: git worktree add /tmp/base REV,
#                 cmake -S /tmp/base -B /tmp/base/build -DCMAKE_BUILD_TYPE=Release,
#                 cmake --build /tmp/base/build --target bench_workloads (for a commit
#                 older than bench_workloads, copy this tree's benchmarks/ into the worktree
#                 first: the workloads use the library's public API only)
#   WORKLOAD      bench_workloads' arguments, quoted, ending in the count: 'close 300' (default:
#                 the rows of RESULTS.md's table, 'box 2000' 'close 300' 'band 4 5 500'
#                 'band 5 8 1000' 'band 8 17 1000' 'city 5' 'rrt 200' 'bounded-rrt 200';
#                 'tails 1 2000' as well checks the rest of paths)
#
#   Relative paths are from the repository's root, as in every script here that builds: the
#   script runs there.
#
# Needs valgrind (apt-get install valgrind). Environment: JOBS (default: nproc).
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=${CSC3D_BENCH_BUILD_DIR:-build-bench}
base_dir=""
workloads=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build_dir=$2; shift 2 ;;
    --base) base_dir=$2; shift 2 ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "instructions.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) workloads+=("$1"); shift ;;
  esac
done
[ ${#workloads[@]} -eq 0 ] && workloads=('box 2000' 'close 300' 'band 4 5 500' 'band 5 8 1000' 'band 8 17 1000'
                                         'city 5' 'rrt 200' 'bounded-rrt 200')
command -v valgrind >/dev/null || { echo "instructions.sh: needs valgrind (apt-get install valgrind)" >&2; exit 1; }

scripts/install-deps.sh
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j"${JOBS:-$(nproc)}" --target bench_workloads
bin="$build_dir/bin/bench_workloads"
base=""
if [ -n "$base_dir" ]; then
  base="$base_dir/bin/bench_workloads"
  [ -x "$base" ] || { echo "instructions.sh: no $base (build the target bench_workloads there)" >&2; exit 1; }
fi

# count BINARY ARGS...: the instructions of one run (callgrind's "Collected") in $counted, its
# output in $out
counted=0
out=""
count() {
  local log
  log=$(mktemp)
  out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>"$log") || {
    echo "instructions.sh: '$*' failed:" >&2; cat "$log" >&2; rm -f "$log"; exit 1; }
  counted=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$log" | tail -n 1)
  rm -f "$log"
}

# net BINARY WORKLOAD: the workload's count less its start-up in $counted, its output in $out
net() {
  local binary=$1 zero args setup
  read -r -a args <<<"$2"
  setup=("${args[@]}")
  setup[${#setup[@]}-1]=0
  count "$binary" "${setup[@]}"
  zero=$counted
  count "$binary" "${args[@]}"
  counted=$((counted - zero))
}

mega() { awk -v n="$1" 'BEGIN { printf "%.1f M", n / 1e6 }'; }

echo "instructions (callgrind), start-up subtracted: $bin${base:+ against $base}"
if [ -n "$base" ]; then
  echo "| workload | base | this build | change | results |"
  echo "|---|---:|---:|---:|---|"
else
  echo "| workload | instructions | results |"
  echo "|---|---:|---|"
fi
for w in "${workloads[@]}"; do
  net "$bin" "$w"; n=$counted; result=$out
  if [ -n "$base" ]; then
    net "$base" "$w"; b=$counted; base_result=$out
    change=$(awk -v a="$b" -v c="$n" 'BEGIN { printf "%+.1f %%", 100 * (c - a) / a }')
    same="differ: $base_result / $result"
    [ "$result" = "$base_result" ] && same="the same ($result)"
    echo "| $w | $(mega "$b") | $(mega "$n") | $change | $same |"
  else
    echo "| $w | $(mega "$n") | $result |"
  fi
done

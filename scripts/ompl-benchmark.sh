#!/usr/bin/env bash
# Runs stock OMPL planners, and csc3d's BoundedRRTstar, in the variable-radius and the
# fixed-radius (rv) CSC state spaces with ompl::tools::Benchmark
# (benchmarks/bench_ompl_planners.cpp): two problems (an empty 2 km box; the first segment of the
# city mission demos/missions/e_city.yaml) x planners RRT, RRTstar, PRMstar, BITstar, KPIECE1,
# EST, BoundedRRTstar x the two spaces. It writes OMPL's .log files, turns them into an SQLite
# database with Debian's ompl_benchmark_statistics (package ompl-demos) that Planner Arena
# (plannerarena.org) loads, and prints a summary: solved %, median time and median path length
# per problem, planner and space.
#
#   scripts/ompl-benchmark.sh [--runs N] [--time SECONDS] [--out DIR] [--planners LIST|all]
#                             [other bench_ompl_planners arguments]
#
# Defaults: 10 runs of at most 1 s per planner, space and problem (about 4 minutes in all);
# --planners all adds RRTConnect, LazyPRMstar and BiEST; --out defaults to
# build-bench/ompl-benchmark. bench_ompl_planners --help lists the other arguments (--mission,
# --segment, --problems, --spaces, --seed, --no-simplify).
# Environment: CSC3D_BENCH_BUILD_DIR (default build-bench), JOBS (default: nproc).
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=${CSC3D_BENCH_BUILD_DIR:-build-bench}
jobs=${JOBS:-$(nproc)}
out=""
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) args+=("$1"); shift ;;
  esac
done
[ -z "$out" ] && out="$build_dir/ompl-benchmark"

scripts/install-deps.sh
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j"$jobs" --target bench_ompl_planners

stats=$(command -v ompl_benchmark_statistics || true)
if [ -z "$stats" ]; then
  for f in /usr/share/ompl/demos/ompl_benchmark_statistics.py /usr/share/ompl/demos/benchmark_statistics.py; do
    [ -f "$f" ] && stats="python3 $f" && break
  done
fi
if [ -z "$stats" ]; then
  echo "ompl-benchmark.sh: ompl_benchmark_statistics not found: install Debian's ompl-demos (scripts/install-deps.sh)" >&2
  exit 1
fi

mkdir -p "$out"
rm -f "$out"/*.log "$out/results.db"
"$build_dir/bin/bench_ompl_planners" --out "$out" "${args[@]}" | tee "$out/run.txt"
mapfile -t logs < <(sed -n 's/^wrote //p' "$out/run.txt")
[ ${#logs[@]} -eq 0 ] && { echo "ompl-benchmark.sh: no log files written" >&2; exit 1; }

echo
$stats "${logs[@]}" -d "$out/results.db" >"$out/statistics.txt"
echo "database: $out/results.db (load it at http://plannerarena.org); log files: ${logs[*]}"
echo
python3 benchmarks/ompl_benchmark_summary.py "$out/results.db" | tee "$out/summary.txt"

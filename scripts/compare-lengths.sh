#!/usr/bin/env bash
# Compares two builds' answers on the same random pairs: bench_workloads lengths (each
# variant's length and the shortest path within a 60 degree pitch bound, to 17 digits) of the
# build BASE and of the build NEW, and for each set of pairs, how many lengths differ, how many
# are longer in NEW or lost (worse: the solver's answer is the shortest root), and how many are
# shorter or new (a root the base missed). What "the same to the bit" and "none longer" in
# benchmarks/RESULTS.md rest on.
#
#   scripts/compare-lengths.sh [--same] BASE_BUILD_DIR NEW_BUILD_DIR [SET ...]
#
#   BASE_BUILD_DIR, NEW_BUILD_DIR   builds with the target bench_workloads built (relative
#            paths are from the current directory: unlike scripts/instructions.sh, this
#            script builds nothing and stays where it is called)
#   SET      'LO HI N SEED': N pairs LO to HI rv apart (default: '0.1 4 10000 31'
#            '0.1 2 10000 34' '4 6 10000 35' '5 17 10000 37' '5 30 10000 38')
#   --same   fail when any length differs (a change meant to give the same results to the bit)
#
# Exits with status 1 when a length is longer or lost in NEW (with --same: when any differs).
set -euo pipefail
same=0
if [ "${1:-}" = "--same" ]; then same=1; shift; fi
[ $# -ge 2 ] || { awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
base="$1/bin/bench_workloads"
new="$2/bin/bench_workloads"
shift 2
for b in "$base" "$new"; do
  [ -x "$b" ] || { echo "compare-lengths.sh: no $b (build the target bench_workloads)" >&2; exit 2; }
done
sets=("$@")
[ ${#sets[@]} -eq 0 ] && sets=('0.1 4 10000 31' '0.1 2 10000 34' '4 6 10000 35' '5 17 10000 37' '5 30 10000 38')
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
worse=0
differing=0
for s in "${sets[@]}"; do
  read -r -a args <<<"$s"
  "$base" lengths "${args[@]}" >"$work/base"
  "$new" lengths "${args[@]}" >"$work/new"
  line=$(paste -d' ' "$work/base" "$work/new" | awk '
    { n = (NF - 2) / 2
      for (i = 2; i <= n + 1; ++i) {
        a = $i; b = $(i + n + 1)
        if (a == b) continue
        ++differ
        tol = 1e-9 * (a > 1 ? a : 1)
        if ((a >= 0 && b < 0) || (a >= 0 && b > a + tol)) ++worse
        else if ((a < 0 && b >= 0) || b < a - tol) ++better
      } }
    END { printf "%d %d %d %d\n", NR, differ, worse, better }')
  read -r pairs differ w better <<<"$line"
  echo "pairs '$s': $pairs pairs, $differ lengths differ, $w longer or lost, $better shorter or new"
  worse=$((worse + w))
  differing=$((differing + differ))
done
[ "$worse" -eq 0 ] && { [ "$same" -eq 0 ] || [ "$differing" -eq 0 ]; }

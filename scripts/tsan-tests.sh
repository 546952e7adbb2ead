#!/usr/bin/env bash
# Builds the tests that use threads with ThreadSanitizer (CSC3D_SANITIZE_THREAD) in ./build-tsan
# and runs them: the state space's per-thread pair cache read from four threads, the world's
# broad phase built lazily under four threads' queries, two planners solving at once on one
# SpaceInformation with the FCL world, and OMPL's ParallelPlan (docs/guarantees.md, "Threads").
#
#   scripts/tsan-tests.sh [extra ctest arguments]
#
# OMPL, FCL and Boost come from Debian's packages, built without ThreadSanitizer: a race inside
# them alone would not be seen, a race between them and this library's code is. A report fails
# the test that triggers it (halt_on_error). Environment: JOBS (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."

jobs=${JOBS:-2}
build=build-tsan
start=$(date +%s)

scripts/install-deps.sh
source scripts/sanitized-build.sh
sanitized_configure "$build" tsan
sanitized_build "$build" "$jobs" test_world test_ompl test_world_ompl
built=$(date +%s)

export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 900 \
  -R '^(Threads\..*|CSCStateSpace\.CacheGivesTheSameAnswersAcrossThreads|World\.ConcurrentQueriesOnAFreshWorld)$' "$@"
end=$(date +%s)
echo "tsan-tests.sh: build $((built - start)) s, tests $((end - built)) s"

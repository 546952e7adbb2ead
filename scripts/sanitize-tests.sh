#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer and UndefinedBehaviorSanitizer (CSC3D_SANITIZE) in
# ./build-asan and runs it, less the tests that cannot run usefully under the sanitizers, so
# that the whole takes well under 10 minutes on two cores (build included).
#
#   scripts/sanitize-tests.sh [extra ctest arguments]
#
# Left out (all of them still run in the plain build of scripts/run-tests.sh):
#   Speed.*, MissionPlanner.PlannerGoesRoundWhatNothingElseClears,
#   MissionFamilies.DubinsAirplanePlannerChainIsRevalidatedPieceByPiece
#                                 wall-clock limits, which a sanitized build does not meet
#   ShortestRoot.*                the solver against the brute-force many-start reference search
#                                 (2.5 minutes under the sanitizers); no code path of its own
#   RandomWorlds.ExactCheckAgreesWithDenseSampling, RandomWorlds.GrazingWithinOneCentimetre
#                                 the exact path check against dense sampling: the same code
#                                 paths run in the other world tests
#   Properties.FixedRadiusTenThousandWellSeparatedPairs, Properties.AnotherVehicle,
#   Properties.LengthMatchesFineSamplingOnAFewPairs
#                                 more of the same random pairs; Properties.PlaneDependent... and
#                                 Properties.GivenRadiiAndWidenedTurns stay
#   test_ompl_planners            stock planners with a time budget: under the sanitizers they
#                                 plan several times slower and their expectations become flaky
#                                 (not built)
#   ompl_package_consumer         installs and builds a consumer project: no sanitizer value
#
#   docs.readme_code_blocks       README's blocks against their files and the csc3d program,
#                                 which this build does not build (docs.readme_core_example stays)
#
# The build is configured as scripts/sanitized-build.sh says.
#
# A sanitizer report fails the test that triggers it (halt_on_error; leaks are reported when
# the test binary exits). Environment: JOBS (build and test parallelism, default 2).
set -euo pipefail
cd "$(dirname "$0")/.."

jobs=${JOBS:-2}
build=build-asan
start=$(date +%s)

scripts/install-deps.sh
source scripts/sanitized-build.sh
sanitized_configure "$build" asan
# the test binaries this build defines, less the planner tests (see above), and the soak
# program that soak.short runs
sanitized_build "$build" "$jobs" test_core test_cli test_world test_world_ompl test_ompl test_mission test_report \
  test_mission_cli test_dubins_airplane readme_core_example csc3d_soak
built=$(date +%s)

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

exclude='^(Speed\..*|MissionPlanner\.PlannerGoesRoundWhatNothingElseClears|MissionFamilies\.DubinsAirplanePlannerChainIsRevalidatedPieceByPiece|ShortestRoot\..*'
exclude+='|RandomWorlds\.ExactCheckAgreesWithDenseSampling|RandomWorlds\.GrazingWithinOneCentimetre'
exclude+='|Properties\.FixedRadiusTenThousandWellSeparatedPairs|Properties\.AnotherVehicle'
exclude+='|Properties\.LengthMatchesFineSamplingOnAFewPairs|ompl_package_consumer|docs\.readme_code_blocks|.*_NOT_BUILT)$'
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 600 -E "$exclude" "$@"
end=$(date +%s)
echo "sanitize-tests.sh: build $((built - start)) s, tests $((end - built)) s"

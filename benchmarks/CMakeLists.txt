# Benchmarks (Google Benchmark). Each binary prints its rows' ratios to a baseline measured in
# the same run (OMPL's DubinsStateSpace::distance), the targets of the benchmark issue, and the
# growth of its scaling families as a fitted exponent. scripts/benchmark.sh builds and runs
# them; scripts/ompl-benchmark.sh runs bench_ompl_planners (ompl::tools::Benchmark).
#
#   bench_solver          the core solver (four variants, shortest only; three radius models)
#   bench_space           CSCStateSpace::distance and interpolate, cold and warm   (csc3d::ompl)
#   bench_world           World::checkPath in 20 and 500 buildings; scaling to 5,000
#   bench_mission         whole missions of demos/missions; scaling in buildings and waypoints
#                                                                                (csc3d::mission)
#   bench_city            a GeoJSON city of up to 500,000 footprints: load and plan, time and
#                         memory per building                                   (csc3d::mission)
#   bench_planning        distance on the pairs planners ask, exact nearest neighbours, RRT* for 1 s
#                                                  (csc3d::ompl, csc3d::mission, csc3d::world)
#   bench_ompl_planners   stock planners in the variable- and fixed-radius spaces, OMPL .log files
#                                                  (csc3d::ompl, csc3d::mission, csc3d::world)
#   bench_families        the path families on demo 07's level pairs against OMPL's OwenStateSpace
#                         (OMPL 1.7 and later): lengths, flyability, time per pair  (csc3d::core)
#   bench_wind            paths in wind on level pairs against OMPL's TrochoidStateSpace (OMPL 2.0
#                         and later): flight times, time per pair                   (csc3d::core)
#   bench_workloads       fixed workloads of the rows above, for counting instructions under
#                         callgrind (scripts/instructions.sh) and for comparing two builds'
#                         answers (scripts/compare-lengths.sh)
#                                                         (csc3d::ompl, csc3d::mission, csc3d::world)
#
# The baseline needs OMPL itself only (not csc3d::ompl), so bench_solver, bench_families,
# bench_wind and bench_world build whenever OMPL is installed, even while the plugin does not.
find_package(benchmark REQUIRED)
find_package(ompl QUIET)
if(NOT ompl_FOUND)
  message(STATUS "benchmarks: OMPL not found, no benchmarks (their baseline is OMPL's DubinsStateSpace)")
  return()
endif()
find_package(Boost REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/csc3dOMPLTarget.cmake)
csc3d_ompl_link_target(CSC3D_BENCH_OMPL)

function(csc3d_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} ${CSC3D_BENCH_OMPL} benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_compile_definitions(${name} PRIVATE CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions")
endfunction()

# --- the solver beside OMPL's DubinsStateSpace ---------------------------------------------
csc3d_benchmark(bench_solver csc3d::core)

# --- the path families beside OMPL's OwenStateSpace, on demo 07's pairs ----------------------
# The pair set and the table are demos/FamilyComparison.h, which demo_07_shortest_flyable prints too.
csc3d_benchmark(bench_families csc3d::core)
target_include_directories(bench_families PRIVATE ${PROJECT_SOURCE_DIR}/demos)

# --- paths in wind beside OMPL's TrochoidStateSpace, on level pairs ---------------------------
csc3d_benchmark(bench_wind csc3d::core)
target_include_directories(bench_wind PRIVATE ${PROJECT_SOURCE_DIR}/demos)

# --- the exact path check and its scaling ----------------------------------------------------
if(TARGET csc3d_world)
  csc3d_benchmark(bench_world csc3d::world csc3d::core)
endif()

# --- the state space, and the planner benchmark ----------------------------------------------
if(TARGET csc3d_ompl)
  csc3d_benchmark(bench_space csc3d::ompl csc3d::core)
  if(TARGET csc3d_mission)
    # the city scene is a mission file (csc3d::mission)
    csc3d_benchmark(bench_ompl_planners csc3d::ompl csc3d::mission csc3d::world csc3d::core)
    csc3d_benchmark(bench_planning csc3d::ompl csc3d::mission csc3d::world csc3d::core)
  endif()
endif()

# --- whole missions and their scaling --------------------------------------------------------
if(TARGET csc3d_mission)
  csc3d_benchmark(bench_mission csc3d::mission csc3d::world csc3d::core)
  csc3d_benchmark(bench_city csc3d::mission csc3d::world csc3d::core)
endif()

# --- fixed workloads, for counting instructions (scripts/instructions.sh) and comparing two
# builds' answers (scripts/compare-lengths.sh) ------------------------------------------------
if(TARGET csc3d_ompl AND TARGET csc3d_world AND TARGET csc3d_mission)
  csc3d_benchmark(bench_workloads csc3d::ompl csc3d::mission csc3d::world csc3d::core)
endif()
if(TARGET bench_workloads AND CSC3D_BUILD_TESTS)
  # the premise of compare-lengths.sh: a build gives the same lengths to the bit, run after run
  add_test(NAME bench_workloads.same_lengths_run_after_run
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/compare-lengths.sh --same ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}
                   "0.1 4 300 31" "5 17 300 37")
  # a band of separations no pair in the box can have is refused at once, not drawn for ever
  add_test(NAME bench_workloads.refuses_a_band_beyond_the_box
           COMMAND sh -c "\"$<TARGET_FILE:bench_workloads>\" band 4 18 3 2>/dev/null; test $? -eq 2")
  set_tests_properties(bench_workloads.refuses_a_band_beyond_the_box PROPERTIES TIMEOUT 20)
endif()

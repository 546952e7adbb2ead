# Benchmarks (Google Benchmark). Each binary prints its rows' ratios to a baseline measured in
# the same run.
find_package(benchmark REQUIRED)

# --- the solver beside OMPL's DubinsStateSpace ---------------------------------------------
if(TARGET csc3d_ompl)
  add_executable(bench_solver bench_solver.cpp)
  target_link_libraries(bench_solver PRIVATE csc3d::core csc3d::ompl benchmark::benchmark)
  set_target_properties(bench_solver PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()

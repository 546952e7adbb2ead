# Numbered demos: each teaches one feature.

# --- 01: the core alone (Eigen only) -------------------------------------------------------
add_executable(demo_01_variable_vs_fixed_radius 01_variable_vs_fixed_radius.cpp)
target_link_libraries(demo_01_variable_vs_fixed_radius PRIVATE csc3d::core)
set_target_properties(demo_01_variable_vs_fixed_radius PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# CLI tests: the argument parser and JSON builder directly (test_arguments.cpp, test_json.cpp),
# and the built csc3d program end to end (test_end_to_end.cpp, which runs the binary whose path
# CSC3D_CLI_PATH gives).
find_package(nlohmann_json 3 REQUIRED)

csc3d_add_test(test_cli
  SOURCES test_arguments.cpp test_json.cpp test_end_to_end.cpp test_solve_wind.cpp
  LIBS csc3d_cli csc3d::core nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE
  CSC3D_CLI_PATH="$<TARGET_FILE:csc3d>"
  CSC3D_VERSION="${PROJECT_VERSION}")
add_dependencies(test_cli csc3d)

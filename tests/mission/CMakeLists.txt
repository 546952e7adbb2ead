# Mission tests: the planner and its fallbacks against an independent brute force (with the
# world tests' helpers, tests/world/WorldTestUtil.h), and "csc3d plan" end to end (the reports
# themselves: tests/report).
# The planner runs are limited to 1.5 s each (most take a few tens of milliseconds).
if(NOT TARGET csc3d_mission)
  return()
endif()

find_package(nlohmann_json 3 REQUIRED)
csc3d_add_test(test_mission
  SOURCES test_planner.cpp test_families.cpp test_mission_file.cpp test_footprints.cpp
  LIBS csc3d::report csc3d::flight csc3d::mission csc3d::world csc3d::core nlohmann_json::nlohmann_json)
target_include_directories(test_mission PRIVATE ${PROJECT_SOURCE_DIR}/tests/world)
target_compile_definitions(test_mission PRIVATE
  CSC3D_MISSION_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CSC3D_MISSION_FILES_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data/files"
  CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions"
  CSC3D_GEO_DIR="${PROJECT_SOURCE_DIR}/demos/geo")

csc3d_add_test(test_mission_cli
  SOURCES test_plan_cli.cpp
  LIBS csc3d::mission csc3d::core nlohmann_json::nlohmann_json)
target_compile_definitions(test_mission_cli PRIVATE
  CSC3D_CLI_PATH="$<TARGET_FILE:csc3d>"
  CSC3D_MISSION_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions"
  CSC3D_MISSION_FILES_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data/files")
add_dependencies(test_mission_cli csc3d)

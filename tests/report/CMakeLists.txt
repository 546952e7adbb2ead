# Tests of csc3d::report: the table, the comparison, the CSV samples and the gnuplot picture of
# planned missions, and the exports for autopilots (against CartConvert, geographiclib-tools) (with the mission tests' helpers, tests/mission/MissionTestUtil.h).
if(NOT TARGET csc3d_report)
  return()
endif()

find_package(nlohmann_json 3 REQUIRED)
find_program(CSC3D_CARTCONVERT CartConvert)
csc3d_add_test(test_report
  SOURCES test_output.cpp test_autopilot_export.cpp
  LIBS csc3d::report csc3d::mission csc3d::world csc3d::geo csc3d::core nlohmann_json::nlohmann_json)
target_include_directories(test_report PRIVATE ${PROJECT_SOURCE_DIR}/tests/mission ${PROJECT_SOURCE_DIR}/tests/world)
target_compile_definitions(test_report PRIVATE
  CSC3D_CARTCONVERT="${CSC3D_CARTCONVERT}"
  CSC3D_MISSION_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/mission/data"
  CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions")

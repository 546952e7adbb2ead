# World tests: the world model and point queries, the exact path check against an independent
# brute force, mission files, the speed of the path check, and (with OMPL) FCLValidityChecker.
find_package(fcl REQUIRED)

csc3d_add_test(test_world
  SOURCES test_world.cpp test_random.cpp test_solver_paths.cpp test_mission.cpp test_speed.cpp
  LIBS csc3d::world csc3d::core fcl)
target_compile_definitions(test_world PRIVATE
  CSC3D_WORLD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions")

# The OMPL validity checker is header-only: it needs the OMPL headers and library only.
find_package(ompl QUIET)
if(OMPL_FOUND OR ompl_FOUND)
  find_library(CSC3D_WORLD_TEST_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIR} NO_DEFAULT_PATH)
  csc3d_add_test(test_world_ompl
    SOURCES test_fcl_validity_checker.cpp
    LIBS csc3d::world csc3d::core ${CSC3D_WORLD_TEST_OMPL_LIBRARY})
  target_include_directories(test_world_ompl PRIVATE ${OMPL_INCLUDE_DIRS})
else()
  message(STATUS "OMPL not found: test_world_ompl is not built")
endif()

# World tests: the world model and point queries, the exact path check against an independent
# brute force, the check of a path's ground image in wind and the speed of the path check
# (FCLValidityChecker: tests/world_ompl; mission files: tests/mission).
find_package(fcl REQUIRED)

csc3d_add_test(test_world
  SOURCES test_world.cpp test_random.cpp test_solver_paths.cpp test_helix.cpp test_speed.cpp
    test_wind_check.cpp test_footprint.cpp
  LIBS csc3d::world csc3d::core fcl)
target_compile_definitions(test_world PRIVATE
  CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions")


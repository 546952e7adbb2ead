# Tests of csc3d::world_ompl: FCLValidityChecker against the world's own queries (with the world
# tests' helpers, tests/world/WorldTestUtil.h, and the README's scene, demos/ReadmeScene.h).
if(NOT TARGET csc3d_world_ompl)
  return()
endif()

csc3d_add_test(test_world_ompl OMPL
  SOURCES test_fcl_validity_checker.cpp test_threads.cpp test_path_families.cpp test_wind_planning.cpp
  LIBS csc3d::world_ompl)
target_include_directories(test_world_ompl PRIVATE ${PROJECT_SOURCE_DIR}/tests/world ${PROJECT_SOURCE_DIR}/demos)

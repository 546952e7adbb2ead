# Tests of the OMPL plugin csc3d::ompl.
if(NOT TARGET csc3d_ompl)
  return()
endif()

csc3d_add_test(test_ompl OMPL
  SOURCES test_state_space.cpp test_motion_validator.cpp test_nearest_neighbors.cpp test_path_families.cpp
    test_wind_space.cpp
    test_bounded_rrtstar.cpp
  LIBS csc3d::ompl)
# The OMPL release CMake found (find_package's ompl_VERSION), against which the test
# Compat.CompiledAgainstTheOMPLThatCMakeFound checks the headers compiled in.
get_target_property(_csc3d_ompl_version csc3d_ompl CSC3D_OMPL_VERSION)
target_compile_definitions(test_ompl PRIVATE CSC3D_EXPECTED_OMPL_VERSION="${_csc3d_ompl_version}")

# Stock planners, 1 s each.
csc3d_add_test(test_ompl_planners OMPL
  SOURCES test_planners.cpp
  LIBS csc3d::ompl)

# The installed package: install this build tree to a temporary prefix, then configure, build and
# run tests/ompl/package_consumer (the README example) against it with find_package(csc3d).
# Needs the whole project built (cmake --install installs every target).
add_test(NAME ompl_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DCSC3D_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCSC3D_PREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package_consumer
    -DCONSUMER_BINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer
    -DCONSUMER_CONFIG=$<CONFIG>
    -DCONSUMER_BUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunPackageConsumer.cmake)
set_tests_properties(ompl_package_consumer PROPERTIES TIMEOUT 900 LABELS "package")

# csc3d::world (FCL cylinders, mission files).
#
# The world model (buildings and cylinders in an FCL broad phase), the exact CSC path check and
# the YAML mission loader. FCL and yaml-cpp stay private: the public headers need only Eigen
# and csc3d::core. The OMPL validity checker, include/csc3d/ompl/FCLValidityChecker.h, is
# header-only: a target using it links csc3d::world and OMPL.
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(csc3d_world
  World.cpp
  PathCollisionChecker.cpp
  Mission.cpp
)
add_library(csc3d::world ALIAS csc3d_world)
set_target_properties(csc3d_world PROPERTIES EXPORT_NAME world OUTPUT_NAME csc3d_world)
target_include_directories(csc3d_world PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(csc3d_world PUBLIC csc3d_core PRIVATE fcl yaml-cpp)

install(TARGETS csc3d_world EXPORT csc3dTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

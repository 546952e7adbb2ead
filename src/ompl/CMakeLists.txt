# csc3d::ompl (the OMPL state space plugin): CSCStateSpace, CSCMotionValidator,
# CSCPathLengthObjective, the setup helpers and the planner BoundedRRTstar. Written against
# OMPL 1.5; builds with 1.6 - 2.0
# (version-specific code: include/csc3d/ompl/Compat.h and cmake/csc3dOMPLTarget.cmake).
option(CSC3D_WITH_OMPL "Build the OMPL plugin csc3d::ompl" ON)
if(NOT CSC3D_WITH_OMPL)
  return()
endif()

find_package(ompl REQUIRED)
find_package(Boost REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/csc3dOMPLTarget.cmake)
csc3d_ompl_link_target(CSC3D_OMPL_LINK GLOBAL)
# ompl_VERSION and ompl_DIR are set by find_package itself (from omplConfigVersion.cmake), for
# every OMPL release; the OMPL_* variables of omplConfig.cmake differ between releases and are
# read only in cmake/csc3dOMPLTarget.cmake.
message(STATUS "csc3d::ompl: OMPL ${ompl_VERSION} from ${ompl_DIR} (linked as ${CSC3D_OMPL_LINK})")

csc3d_add_library(NAME ompl
  SOURCES
    CSCStateSpace.cpp
    CSCStateSampler.cpp
    CSCPositionProjection.cpp
    PairCache.cpp
    CSCMotionValidator.cpp
    CSCPathLengthObjective.cpp
    Setup.cpp
    BoundedRRTstar.cpp
  PUBLIC_LINKS csc3d::core ${CSC3D_OMPL_LINK})
# The release CMake found, for the test that the headers compiled in are that release's
# (tests/ompl/CMakeLists.txt).
set_target_properties(csc3d_ompl PROPERTIES CSC3D_OMPL_VERSION "${ompl_VERSION}")

# csc3d::ompl (the OMPL state space plugin): CSCStateSpace, CSCMotionValidator,
# CSCPathLengthObjective and the setup helpers. Written against OMPL 1.5; builds with 1.6 - 2.0
# (version-specific code: include/csc3d/ompl/Compat.h and cmake/csc3dOMPLTarget.cmake).
option(CSC3D_WITH_OMPL "Build the OMPL plugin csc3d::ompl" ON)
if(NOT CSC3D_WITH_OMPL)
  return()
endif()

find_package(ompl REQUIRED)
find_package(Boost REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/csc3dOMPLTarget.cmake)
csc3d_ompl_link_target(CSC3D_OMPL_LINK GLOBAL)
message(STATUS "csc3d::ompl: OMPL ${OMPL_VERSION} (linked as ${CSC3D_OMPL_LINK})")

csc3d_add_library(NAME ompl
  SOURCES
    CSCStateSpace.cpp
    CSCStateSampler.cpp
    CSCPositionProjection.cpp
    PairCache.cpp
    CSCMotionValidator.cpp
    CSCPathLengthObjective.cpp
    Setup.cpp
  PUBLIC_LINKS csc3d::core ${CSC3D_OMPL_LINK})

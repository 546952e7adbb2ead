# csc3d::flight (docs/fly.md): the point-mass model of the aircraft and its RK4 step
# (PointMass.h), the path to follow and the path-following guidance law (Guidance.h), and
# flying a path or a planned mission with the figures of the flight (Flight.h). Eigen, the core,
# and the mission and world layers for flying missions.
if(NOT TARGET csc3d_mission)
  return()
endif()

csc3d_add_library(NAME flight
  SOURCES
    PointMass.cpp
    Aircraft.cpp
    ReferencePath.cpp
    Guidance.cpp
    Flight.cpp
  PUBLIC_LINKS csc3d_mission csc3d_world csc3d_core)

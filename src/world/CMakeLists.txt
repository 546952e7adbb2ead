# csc3d::world (FCL cylinders).
#
# The world model (buildings and cylinders in an FCL broad phase) and the exact CSC path check.
# FCL stays private: the public headers need only Eigen and csc3d::core. The OMPL validity
# checker of a world is csc3d::world_ompl (src/world_ompl); the mission file is csc3d::mission's.
find_package(fcl REQUIRED)

csc3d_add_library(NAME world
  SOURCES
    World.cpp
    BroadPhase.cpp
    WindPathCheck.cpp
    PathCollisionChecker.cpp
    Footprint.cpp
  PUBLIC_LINKS csc3d_core
  PRIVATE_LINKS fcl)

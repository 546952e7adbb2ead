# csc3d::world (FCL cylinders, mission files).
#
# The world model (buildings and cylinders in an FCL broad phase), the exact CSC path check and
# the YAML mission loader. FCL and yaml-cpp stay private: the public headers need only Eigen
# and csc3d::core. The OMPL validity checker of a world is csc3d::world_ompl (src/world_ompl).
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)

csc3d_add_library(NAME world
  SOURCES
    World.cpp
    PathCollisionChecker.cpp
    Mission.cpp
  PUBLIC_LINKS csc3d_core
  PRIVATE_LINKS fcl yaml-cpp)

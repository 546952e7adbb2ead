# csc3d::world_ompl: FCLValidityChecker (include/csc3d/world_ompl/FCLValidityChecker.h), the
# OMPL state validity checker of a csc3d::World, with the exact path check of the CSC motion
# validator. Header-only; linking it links csc3d::world and csc3d::ompl, so that a program using
# the checker gets World::checkPath and the OMPL plugin. Built when both are.
if(NOT TARGET csc3d_world OR NOT TARGET csc3d_ompl)
  return()
endif()

csc3d_add_library(NAME world_ompl INTERFACE
  PUBLIC_LINKS csc3d::world csc3d::ompl)

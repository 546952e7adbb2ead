install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/csc3d DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")

# The geometry core (Eigen only): see src/core.
add_subdirectory(core)
# The command-line program.
add_subdirectory(cli)

# The collision world (FCL) and mission files: see src/world.
add_subdirectory(world)
# The OMPL plugin: see src/ompl.
add_subdirectory(ompl)
# The OMPL validity checker of the world (header-only; needs both): see src/world_ompl.
add_subdirectory(world_ompl)
# Waypoint missions (the planner and its reports): see src/mission.
add_subdirectory(mission)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/csc3d DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")

# core: the geometry core (Eigen only). world: the collision world (FCL) and mission files.
# ompl: the OMPL plugin. world_ompl: the OMPL validity checker of a world (header-only; built
# when world and ompl are). mission: waypoint missions, the planner and its fallbacks. flight:
# the point-mass aircraft, its guidance law and flying a planned mission. flight_jsbsim: the
# six-degree-of-freedom aircraft, flown by JSBSim's executable under csc3d's inner loops. report: the
# reports of a mission (tables, CSV, pictures). cli: the command-line program.
foreach(layer IN LISTS CSC3D_LAYERS)
  add_subdirectory(${layer})
endforeach()

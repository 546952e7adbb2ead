# csc3d::core -- the geometry core (Vehicle, RadiusModel, CSCSolver, CSCPath). Eigen only.
add_library(csc3d_core
  Vehicle.cpp
  Configuration.cpp
  RadiusModel.cpp
  CSCPath.cpp
  CSCSolver.cpp
)
add_library(csc3d::core ALIAS csc3d_core)
set_target_properties(csc3d_core PROPERTIES EXPORT_NAME core OUTPUT_NAME csc3d_core)
target_include_directories(csc3d_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(csc3d_core PUBLIC Eigen3::Eigen)
# The solver never reads errno: this lets sqrt compile to one instruction on its hot path.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(csc3d_core PRIVATE -fno-math-errno)
endif()

install(TARGETS csc3d_core EXPORT csc3dTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/csc3d DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")

# The command-line program.
add_subdirectory(cli)

# The collision world (FCL) and mission files: see src/world.
add_subdirectory(world)
# The OMPL plugin: see src/ompl.
add_subdirectory(ompl)
# Waypoint missions (the planner and its reports): see src/mission.
add_subdirectory(mission)

# csc3d::mission (waypoint missions, SPEC section 7).
#
# MissionPlanner: for each pair of waypoints the shortest clear CSC variant, the other variants,
# a wider turn, then (with OMPL) a stock planner in the CSC state space; and the reports of a
# mission: the table, the fixed-radius comparison, CSV samples and the gnuplot picture. Without
# the OMPL plugin (CSC3D_WITH_OMPL=OFF) the library is built without the planner fallback.
add_library(csc3d_mission
  MissionPlanner.cpp
  PieceFinder.cpp
  MissionText.cpp
  MissionPlot.cpp
)
add_library(csc3d::mission ALIAS csc3d_mission)
set_target_properties(csc3d_mission PROPERTIES EXPORT_NAME mission OUTPUT_NAME csc3d_mission)
target_include_directories(csc3d_mission PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(csc3d_mission PUBLIC csc3d_world csc3d_core)
if(TARGET csc3d_ompl)
  target_sources(csc3d_mission PRIVATE PlannerFallback.cpp)
  target_compile_definitions(csc3d_mission PRIVATE CSC3D_MISSION_HAS_OMPL)
  target_link_libraries(csc3d_mission PRIVATE csc3d_ompl)
else()
  message(STATUS "csc3d::mission: built without the planner fallback (no csc3d::ompl)")
endif()

install(TARGETS csc3d_mission EXPORT csc3dTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

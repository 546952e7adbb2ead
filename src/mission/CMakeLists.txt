# csc3d::mission (waypoint missions, docs/method.md section 10).
#
# Mission: the YAML mission file (yaml-cpp stays private). MissionPlanner: for each pair of waypoints the shortest clear CSC variant, the other variants,
# a wider turn, then (with OMPL) a stock planner in the CSC state space. Without the OMPL plugin
# (CSC3D_WITH_OMPL=OFF) the library is built without the planner fallback. The reports of a
# mission are csc3d::report (src/report).
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
csc3d_add_library(NAME mission
  SOURCES
    Mission.cpp
    Footprints.cpp
    MissionPlanner.cpp
    PieceFinder.cpp
  PUBLIC_LINKS csc3d_world csc3d_geo csc3d_core
  PRIVATE_LINKS yaml-cpp nlohmann_json::nlohmann_json)
if(TARGET csc3d_world_ompl)
  target_sources(csc3d_mission PRIVATE PlannerFallback.cpp)
  target_compile_definitions(csc3d_mission PRIVATE CSC3D_MISSION_HAS_OMPL)
  target_link_libraries(csc3d_mission PRIVATE csc3d_world_ompl)
else()
  message(STATUS "csc3d::mission: built without the planner fallback (no csc3d::ompl)")
endif()

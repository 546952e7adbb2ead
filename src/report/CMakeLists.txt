# csc3d::report (every output format): the per-segment table, the comparison of the variable- and
# fixed-radius paths, CSV samples along the path, and the gnuplot picture
# (include/csc3d/report/MissionOutput.h), those of a flown mission: its table, its states as CSV
# and its picture (include/csc3d/report/FlightOutput.h), and the JSON of every result
# (include/csc3d/report/Json.h), and the exports a ground station and an autopilot take
# (include/csc3d/report/AutopilotOutput.h). Used by the command line
# and the demos; the planner itself (csc3d::mission) writes no text.
if(NOT TARGET csc3d_mission)
  return()
endif()

find_package(nlohmann_json 3 REQUIRED)
csc3d_add_library(NAME report
  SOURCES
    MissionText.cpp
    MissionPlot.cpp
    FlightText.cpp
    FlightPlot.cpp
    Gnuplot.cpp
    Json.cpp
    AutopilotExport.cpp
  PUBLIC_LINKS csc3d_flight csc3d_mission csc3d_world csc3d_geo csc3d_core nlohmann_json::nlohmann_json)

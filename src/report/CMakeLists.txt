# csc3d::report (the reports of a planned mission, for people): the per-segment table, the
# comparison of the variable- and fixed-radius paths, CSV samples along the path, and the gnuplot
# picture (include/csc3d/report/MissionOutput.h), and those of a flown mission: its table, its
# states as CSV and its picture (include/csc3d/report/FlightOutput.h). Used by the command line
# and the demos; the planner itself (csc3d::mission) writes no text.
if(NOT TARGET csc3d_mission)
  return()
endif()

csc3d_add_library(NAME report
  SOURCES
    MissionText.cpp
    MissionPlot.cpp
  PUBLIC_LINKS csc3d_flight csc3d_mission csc3d_world csc3d_core)

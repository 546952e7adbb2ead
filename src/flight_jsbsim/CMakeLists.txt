# csc3d::flight_jsbsim (docs/fly6dof.md): a six-degree-of-freedom aircraft for a flight, the
# Aerosonde (aircraft/aerosonde/aerosonde.xml, from Beard and McLain 2012) flown by JSBSim's
# standalone executable, stepped frame by frame through its socket input (JSBSimSession.h),
# under csc3d's inner loops (Autopilot.h) and the flight's guidance (JSBSimAircraft.h). JSBSim
# is a program run at run time, not a library: the build only records where it is
# (scripts/install-deps.sh unpacks it from Debian's flightgear package).
if(NOT TARGET csc3d_flight)
  return()
endif()

find_program(CSC3D_JSBSIM_EXECUTABLE NAMES JSBSim
  PATHS /usr/local/lib/csc3d/jsbsim /usr/games /usr/local/bin
  DOC "JSBSim's standalone executable (scripts/install-deps.sh installs it)")
if(CSC3D_JSBSIM_EXECUTABLE)
  message(STATUS "flight_jsbsim: JSBSim is ${CSC3D_JSBSIM_EXECUTABLE}")
else()
  message(STATUS "flight_jsbsim: no JSBSim executable found; the 6-DOF flights need one at run time "
                 "(scripts/install-deps.sh, or CSC3D_JSBSIM=path)")
  set(CSC3D_JSBSIM_EXECUTABLE "")
endif()

csc3d_add_library(NAME flight_jsbsim
  SOURCES
    JSBSimSession.cpp
    Autopilot.cpp
    JSBSimAircraft.cpp
  PUBLIC_LINKS csc3d_flight csc3d_core)
target_compile_definitions(csc3d_flight_jsbsim PRIVATE
  CSC3D_JSBSIM_EXECUTABLE="${CSC3D_JSBSIM_EXECUTABLE}"
  CSC3D_JSBSIM_AIRCRAFT_ROOT="${CMAKE_CURRENT_SOURCE_DIR}")

# The six-degree-of-freedom aircraft (docs/fly6dof.md): the exchange with JSBSim and its errors,
# the Aerosonde's trim and steady turn against the point mass, the inner loops' step responses, and a
# shipped mission flown (test_jsbsim.cpp). They run JSBSim's executable: when the build found
# one (scripts/install-deps.sh installs it) they must pass; without one they skip, saying so.
if(NOT TARGET csc3d_flight_jsbsim)
  return()
endif()

csc3d_add_test(test_flight_jsbsim LOCK jsbsim
  SOURCES test_jsbsim.cpp
  LIBS csc3d::flight_jsbsim csc3d::flight csc3d::mission csc3d::world csc3d::core)
target_compile_definitions(test_flight_jsbsim PRIVATE
  CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions"
  CSC3D_JSBSIM_FOUND=$<BOOL:${CSC3D_JSBSIM_EXECUTABLE}>)

# Flight tests: the point-mass model and its RK4 step against closed-form turns
# (test_point_mass.cpp), the guidance law onto lines and circles (test_guidance.cpp), and
# flying the shipped missions (test_fly_mission.cpp).
if(NOT TARGET csc3d_flight)
  return()
endif()

csc3d_add_test(test_flight
  SOURCES test_point_mass.cpp test_guidance.cpp test_fly_mission.cpp test_fly_in_wind.cpp
  LIBS csc3d::flight csc3d::mission csc3d::world csc3d::core)
target_compile_definitions(test_flight PRIVATE
  CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions")

# "csc3d fly" end to end: the built program on the shipped missions and on bad arguments.
if(TARGET csc3d)
  find_package(nlohmann_json 3 REQUIRED)
  csc3d_add_test(test_fly_cli LOCK jsbsim
    SOURCES test_fly_cli.cpp
    LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(test_fly_cli PRIVATE
    CSC3D_CLI_PATH="$<TARGET_FILE:csc3d>"
    CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions"
    CSC3D_JSBSIM_FOUND=$<BOOL:${CSC3D_JSBSIM_EXECUTABLE}>)
  add_dependencies(test_fly_cli csc3d)
endif()

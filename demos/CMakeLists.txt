# Numbered demos: each teaches one feature.

# csc3d_demo(NN_name LIBS target... [MISSIONS]): demo_NN_name from NN_name.cpp, linked to the
# targets, in the build's bin/; with MISSIONS it finds the shipped missions (CSC3D_MISSIONS_DIR).
function(csc3d_demo name)
  cmake_parse_arguments(D "MISSIONS" "" "LIBS" ${ARGN})
  add_executable(demo_${name} ${name}.cpp)
  target_link_libraries(demo_${name} PRIVATE ${D_LIBS})
  if(D_MISSIONS)
    target_compile_definitions(demo_${name} PRIVATE CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions")
  endif()
  set_target_properties(demo_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endfunction()

# --- 01: the core alone (Eigen only) -------------------------------------------------------
csc3d_demo(01_variable_vs_fixed_radius LIBS csc3d::core)

# demo_07_shortest_flyable: the path families (csc, dubins-airplane, shortest-flyable) against the
# fixed-radius CSC path on random level pairs, every path checked for flyability.
csc3d_demo(07_shortest_flyable LIBS csc3d::core)

# --- csc3d::ompl demo (OMPL plugin) -------------------------------------------------------------
# demo_02_ompl_variable_vs_fixed: a stock planner in the variable-radius and the fixed-radius (rv)
# CSC state spaces, same start and goal; prints both lengths and the saving.
if(TARGET csc3d_ompl)
  csc3d_demo(02_ompl_variable_vs_fixed LIBS csc3d::ompl)
endif()
# demo_08_ompl_path_families: RRT* round two buildings in the CSC state space of each path family
# (csc at rv, csc, dubins-airplane, shortest-flyable), every edge checked as flown.
if(TARGET csc3d_world_ompl)
  csc3d_demo(08_ompl_path_families LIBS csc3d::world_ompl)
  # demo_09_ompl_bounded_rrtstar: OMPL's RRT* against csc3d's BoundedRRTstar in the same scene and
  # time, variable and fixed radius: iterations, pairs solved, length, every edge checked as flown.
  csc3d_demo(09_ompl_bounded_rrtstar LIBS csc3d::world_ompl)
endif()
# --- end of the csc3d::ompl demo ----------------------------------------------------------------

# --- csc3d::mission demos (waypoint missions, their reports by csc3d::report) --------------------
# demo_03_mission_compare: the shipped missions (a)-(e) and the tour, variable against fixed radius.
# demo_04_mission_statistics: the saving over 10,000 random pairs (well separated and close).
# demo_05_mission_planners: which stock planner the last fallback uses, by measurement.
if(TARGET csc3d_report)
  foreach(_csc3d_demo 03_mission_compare 04_mission_statistics 05_mission_planners)
    csc3d_demo(${_csc3d_demo} LIBS csc3d::mission csc3d::report MISSIONS)
  endforeach()
endif()
# --- end of the csc3d::mission demos ------------------------------------------------------------

# --- csc3d::flight demo (the planned paths flown) ----------------------------------------------
# demo_06_fly_tour: the tour flown in still air, paths joined tighter than the planes allow, and
# the wind each shipped mission stands with the variable and the fixed radius.
if(TARGET csc3d_flight AND TARGET csc3d_report)
  csc3d_demo(06_fly_tour LIBS csc3d::flight csc3d::report MISSIONS)
endif()
# demo_10_fly_in_wind: every shipped mission planned for a steady wind of 0.2 to 0.6 of the airspeed
# and flown in it, beside the still-air plan; then an unknown wind against the tracking clearance.
if(TARGET csc3d_flight)
  csc3d_demo(10_fly_in_wind LIBS csc3d::flight MISSIONS)
endif()
# demo_11_fly_6dof: every shipped mission flown in six degrees of freedom by JSBSim's Aerosonde
# beside the point mass, in still air and in wind; then the load margin against its error.
if(TARGET csc3d_flight_jsbsim)
  csc3d_demo(11_fly_6dof LIBS csc3d::flight_jsbsim MISSIONS)
endif()
# --- end of the csc3d::flight demo --------------------------------------------------------------

# Numbered demos: each teaches one feature.

# --- 01: the core alone (Eigen only) -------------------------------------------------------
add_executable(demo_01_variable_vs_fixed_radius 01_variable_vs_fixed_radius.cpp)
target_link_libraries(demo_01_variable_vs_fixed_radius PRIVATE csc3d::core)
set_target_properties(demo_01_variable_vs_fixed_radius PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# demo_07_shortest_flyable: the path families (csc, dubins-airplane, shortest-flyable) against the
# fixed-radius CSC path on random level pairs, every path checked for flyability.
add_executable(demo_07_shortest_flyable 07_shortest_flyable.cpp)
target_link_libraries(demo_07_shortest_flyable PRIVATE csc3d::core)
set_target_properties(demo_07_shortest_flyable PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# --- csc3d::ompl demo (OMPL plugin) -------------------------------------------------------------
# demo_02_ompl_variable_vs_fixed: a stock planner in the variable-radius and the fixed-radius (rv)
# CSC state spaces, same start and goal; prints both lengths and the saving.
if(TARGET csc3d_ompl)
  add_executable(demo_02_ompl_variable_vs_fixed 02_ompl_variable_vs_fixed.cpp)
  target_link_libraries(demo_02_ompl_variable_vs_fixed PRIVATE csc3d::ompl)
  set_target_properties(demo_02_ompl_variable_vs_fixed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
# demo_08_ompl_path_families: RRT* round two buildings in the CSC state space of each path family
# (csc at rv, csc, dubins-airplane, shortest-flyable), every edge checked as flown.
if(TARGET csc3d_world_ompl)
  add_executable(demo_08_ompl_path_families 08_ompl_path_families.cpp)
  target_link_libraries(demo_08_ompl_path_families PRIVATE csc3d::world_ompl)
  set_target_properties(demo_08_ompl_path_families PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  # demo_09_ompl_bounded_rrtstar: OMPL's RRT* against csc3d's BoundedRRTstar in the same scene and
  # time, variable and fixed radius: iterations, pairs solved, length, every edge checked as flown.
  add_executable(demo_09_ompl_bounded_rrtstar 09_ompl_bounded_rrtstar.cpp)
  target_link_libraries(demo_09_ompl_bounded_rrtstar PRIVATE csc3d::world_ompl)
  set_target_properties(demo_09_ompl_bounded_rrtstar PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
# --- end of the csc3d::ompl demo ----------------------------------------------------------------

# --- csc3d::mission demos (waypoint missions, their reports by csc3d::report) --------------------
# demo_03_mission_compare: the shipped missions (a)-(e) and the tour, variable against fixed radius.
# demo_04_mission_statistics: the saving over 10,000 random pairs (well separated and close).
# demo_05_mission_planners: which stock planner the last fallback uses, by measurement.
if(TARGET csc3d_report)
  foreach(_csc3d_demo 03_mission_compare 04_mission_statistics 05_mission_planners)
    add_executable(demo_${_csc3d_demo} ${_csc3d_demo}.cpp)
    target_link_libraries(demo_${_csc3d_demo} PRIVATE csc3d::mission csc3d::report)
    target_compile_definitions(demo_${_csc3d_demo} PRIVATE CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions")
    set_target_properties(demo_${_csc3d_demo} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  endforeach()
endif()
# --- end of the csc3d::mission demos ------------------------------------------------------------

# --- csc3d::flight demo (the planned paths flown) ----------------------------------------------
# demo_06_fly_tour: the tour flown in still air, paths joined tighter than the planes allow, and
# the wind each shipped mission stands with the variable and the fixed radius.
if(TARGET csc3d_flight AND TARGET csc3d_report)
  add_executable(demo_06_fly_tour 06_fly_tour.cpp)
  target_link_libraries(demo_06_fly_tour PRIVATE csc3d::flight csc3d::report)
  target_compile_definitions(demo_06_fly_tour PRIVATE CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions")
  set_target_properties(demo_06_fly_tour PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
# demo_10_fly_in_wind: every shipped mission planned for a steady wind of 0.2 to 0.6 of the airspeed
# and flown in it, beside the still-air plan; then an unknown wind against the tracking clearance.
if(TARGET csc3d_flight)
  add_executable(demo_10_fly_in_wind 10_fly_in_wind.cpp)
  target_link_libraries(demo_10_fly_in_wind PRIVATE csc3d::flight)
  target_compile_definitions(demo_10_fly_in_wind PRIVATE CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions")
  set_target_properties(demo_10_fly_in_wind PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
# demo_11_fly_6dof: every shipped mission flown in six degrees of freedom by JSBSim's Aerosonde
# beside the point mass, in still air and in wind; then the load margin against its error.
if(TARGET csc3d_flight_jsbsim)
  add_executable(demo_11_fly_6dof 11_fly_6dof.cpp)
  target_link_libraries(demo_11_fly_6dof PRIVATE csc3d::flight_jsbsim)
  target_compile_definitions(demo_11_fly_6dof PRIVATE CSC3D_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/demos/missions")
  set_target_properties(demo_11_fly_6dof PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
# --- end of the csc3d::flight demo --------------------------------------------------------------

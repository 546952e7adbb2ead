csc3d_add_test(test_core
  SOURCES test_vehicle.cpp test_solver.cpp test_solver_search.cpp test_solver_fast.cpp test_reference_cases.cpp test_properties.cpp
    test_path.cpp test_arc_geometry.cpp test_bounds.cpp test_wind.cpp test_trigonometry.cpp
  LIBS csc3d::core)
csc3d_add_test(test_dubins_airplane
  SOURCES test_dubins_airplane.cpp test_dubins_airplane_degenerate.cpp test_dubins_airplane_sampling.cpp
    test_dubins_airplane_level.cpp
    test_flyability.cpp test_path_family.cpp
  LIBS csc3d::core)

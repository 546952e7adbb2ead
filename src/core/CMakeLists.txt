# csc3d::core -- the geometry core (Vehicle, RadiusModel, CSCSolver, CSCPath, Helix, the
# Dubins-airplane paths and the flyability check). Eigen only.
csc3d_add_library(NAME core
  SOURCES
    Vehicle.cpp
    Configuration.cpp
    RadiusModel.cpp
    CSCPath.cpp
    ArcGeometry.cpp
    Helix.cpp
    CSCSolver.cpp
    DubinsAirplanePath.cpp
    DubinsAirplaneSolver.cpp
    Flyability.cpp
    PathFamily.cpp
    Bounds.cpp
    PathCheck.cpp
    Format.cpp
    Wind.cpp
  PUBLIC_LINKS Eigen3::Eigen)
# The solver never reads errno: this lets sqrt compile to one instruction on its hot path.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(csc3d_core PRIVATE -fno-math-errno)
endif()

# The csc3d command-line program (see src/cli).
#
# csc3d_cli: the argument parsing, JSON and text output of the program, as a library so that
# tests/cli can test them directly. csc3d: the program itself (main.cpp dispatches on the
# subcommand).
find_package(nlohmann_json 3 REQUIRED)

add_library(csc3d_cli STATIC
  Arguments.cpp
  Json.cpp
  Text.cpp
  Solve.cpp
  Plan.cpp
  Export.cpp
  Fly.cpp
)
target_include_directories(csc3d_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csc3d_cli PUBLIC csc3d::core csc3d::mission csc3d::flight csc3d::flight_jsbsim csc3d::report
  nlohmann_json::nlohmann_json)

add_executable(csc3d main.cpp)
target_link_libraries(csc3d PRIVATE csc3d_cli)
target_compile_definitions(csc3d PRIVATE CSC3D_VERSION="${PROJECT_VERSION}")
set_target_properties(csc3d PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

install(TARGETS csc3d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(BUILD_SHARED_LIBS)
  # Find the installed csc3d_core next to the program.
  set_target_properties(csc3d PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

# The soak program csc3d_soak (see soak.cpp; scripts/soak.sh builds it in build-soak and runs it):
# soak.cpp its options and its loop over the pairs, SoakPairs the pairs, SoakChecks the checks of
# the solver, SoakFamilies those of the flyable families, SoakReport the counts and the summary,
# SoakOmpl the OMPL part (with the plugin only).
#
# Either a project of its own, built by scripts/soak.sh (cmake -S tests/soak -B build-soak), which
# then builds the library from the repository root without tests, benchmarks or demos; or a
# subdirectory of the csc3d build (add_subdirectory(soak) in tests/CMakeLists.txt), which uses
# the targets already defined there. With the OMPL plugin built, the soak also drives
# CSCStateSpace; without it (CSC3D_WITH_OMPL=OFF, or OMPL missing) it soaks the solver alone.
cmake_minimum_required(VERSION 3.16)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(csc3d_soak LANGUAGES CXX)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CSC3D_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(CSC3D_BUILD_BENCHMARKS OFF CACHE BOOL "" FORCE)
  set(CSC3D_BUILD_DEMOS OFF CACHE BOOL "" FORCE)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. csc3d)
endif()

add_executable(csc3d_soak soak.cpp SoakPairs.cpp SoakReport.cpp SoakChecks.cpp SoakFamilies.cpp)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(csc3d_soak PRIVATE -Wall -Wextra)
endif()
target_include_directories(csc3d_soak PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(csc3d_soak PRIVATE csc3d::core)
if(TARGET csc3d_ompl)
  target_sources(csc3d_soak PRIVATE SoakOmpl.cpp)
  target_link_libraries(csc3d_soak PRIVATE csc3d::ompl)
  target_compile_definitions(csc3d_soak PRIVATE CSC3D_SOAK_WITH_OMPL)
else()
  message(STATUS "csc3d_soak: no OMPL plugin, the soak drives the solver only")
endif()
set_target_properties(csc3d_soak PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

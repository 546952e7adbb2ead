cmake_minimum_required(VERSION 3.16)
project(csc3d VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Variable-radius 3D CSC paths for fixed-wing MAVs, as an OMPL state space")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(CSC3D_BUILD_TESTS "Build the test suite" ON)
option(CSC3D_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(CSC3D_BUILD_DEMOS "Build the demos" ON)
option(CSC3D_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CSC3D_SANITIZE_THREAD "Build with ThreadSanitizer (not with CSC3D_SANITIZE)" OFF)

include(GNUInstallDirs)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra)
endif()
if(CSC3D_SANITIZE AND CSC3D_SANITIZE_THREAD)
  message(FATAL_ERROR "CSC3D_SANITIZE and CSC3D_SANITIZE_THREAD cannot be combined: build twice")
endif()
if(CSC3D_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CSC3D_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

include(cmake/csc3dAddLibrary.cmake)

# The layers, each after those it needs: src/<layer> builds it (a library csc3d::<layer>; cli
# the program) and tests/<layer> tests it.
set(CSC3D_LAYERS core world ompl world_ompl mission flight report cli)
add_subdirectory(src)

if(CSC3D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CSC3D_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(CSC3D_BUILD_DEMOS)
  add_subdirectory(demos)
endif()
include(cmake/Packaging.cmake)

# libFuzzer harnesses (Clang only): see tests/fuzz and scripts/fuzz.sh.
option(CSC3D_BUILD_FUZZERS "Build the libFuzzer harnesses in tests/fuzz (needs Clang)" OFF)
if(CSC3D_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

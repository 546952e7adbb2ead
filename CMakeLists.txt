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
set(CSC3D_LAYERS core geo world ompl world_ompl mission flight flight_jsbsim report cli)
add_subdirectory(src)

# The Python module (python/): ON by default when pybind11 and the Python 3 development files
# (with NumPy) are found. The interpreter is the system's /usr/bin/python3 when there is one (its
# numpy and pytest are the Debian packages scripts/install-deps.sh installs), unless
# -DPython3_EXECUTABLE=... names another.
if(NOT DEFINED Python3_EXECUTABLE AND NOT DEFINED Python3_ROOT_DIR AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.7 QUIET COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
# Not under the sanitizers by default: their runtime would have to be loaded before the
# interpreter's own code (scripts/sanitize-tests.sh and tsan-tests.sh turn it off too).
if(Python3_FOUND AND pybind11_FOUND AND NOT CSC3D_SANITIZE AND NOT CSC3D_SANITIZE_THREAD)
  set(_csc3d_python_default ON)
else()
  set(_csc3d_python_default OFF)
endif()
option(CSC3D_WITH_PYTHON "Build the Python module (needs pybind11 and Python 3 with NumPy)" ${_csc3d_python_default})
if(CSC3D_WITH_PYTHON AND NOT (Python3_FOUND AND pybind11_FOUND))
  message(FATAL_ERROR "CSC3D_WITH_PYTHON: needs pybind11 (pybind11-dev) and Python 3 with its development "
                      "files and NumPy (python3-dev, python3-numpy)")
endif()
if(NOT CSC3D_WITH_PYTHON)
  message(STATUS "csc3d Python module: off (pybind11 found: ${pybind11_FOUND}; Python 3 development files "
                 "and NumPy found: ${Python3_FOUND}; off by default in a sanitized build)")
endif()

if(CSC3D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CSC3D_WITH_PYTHON)
  add_subdirectory(python)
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

# The Python module: the package `csc3d` (csc3d/__init__.py) around the extension csc3d._csc3d
# (pybind11 bindings of the core, the world, the mission planner and its report, the flight layer;
# sources in src/).
# Built into ${CMAKE_CURRENT_BINARY_DIR}/csc3d, so that PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}
# imports it; tests/ run with pytest under CTest; installed into the prefix's site-packages.
# The top-level CMakeLists.txt finds Python3 and pybind11 (CSC3D_WITH_PYTHON).
if(NOT TARGET csc3d_cli OR NOT TARGET csc3d_report)
  message(STATUS "csc3d Python module: not built (it needs the report layer, and its tests the command line)")
  return()
endif()

pybind11_add_module(csc3d_python MODULE
  src/Module.cpp
  src/Core.cpp
  src/Families.cpp
  src/Wind.cpp
  src/World.cpp
  src/Mission.cpp
  src/Flight.cpp
  src/Autopilot.cpp)
target_link_libraries(csc3d_python PRIVATE csc3d::core csc3d::world csc3d::mission csc3d::flight csc3d::flight_jsbsim
  csc3d::report)
set(CSC3D_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/csc3d)
set_target_properties(csc3d_python PROPERTIES
  OUTPUT_NAME _csc3d
  LIBRARY_OUTPUT_DIRECTORY ${CSC3D_PYTHON_PACKAGE_DIR})
configure_file(csc3d/__init__.py ${CSC3D_PYTHON_PACKAGE_DIR}/__init__.py COPYONLY)

# Site-packages relative to the prefix, asked of the interpreter itself: Debian's scheme
# deb_system when it has it (lib/python3/dist-packages, on the path of /usr/bin/python3 for the
# prefix /usr; its default scheme would give local/lib/python3.X/dist-packages), else its default
# platlib relative to sys.prefix (e.g. lib/python3.X/site-packages). Not Python3_SITEARCH: that
# comes from distutils when it is installed and from the default scheme when not.
if(NOT DEFINED CSC3D_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
      "import os, sys, sysconfig\nscheme = 'deb_system' if 'deb_system' in sysconfig.get_scheme_names() else None\npath = sysconfig.get_path('platlib', scheme) if scheme else sysconfig.get_path('platlib')\nprint(os.path.relpath(path, sys.prefix).replace(os.sep, '/'))"
    OUTPUT_VARIABLE _csc3d_python_site OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _csc3d_python_rc)
  # Not under the interpreter's prefix: the Debian directory (not CMAKE_INSTALL_LIBDIR, whose
  # multiarch lib/<triplet> is not on Python's path).
  if(NOT _csc3d_python_rc EQUAL 0 OR _csc3d_python_site STREQUAL "" OR _csc3d_python_site MATCHES "^\\.\\.")
    set(_csc3d_python_site lib/python3/dist-packages)
  endif()
endif()
set(CSC3D_PYTHON_INSTALL_DIR ${_csc3d_python_site} CACHE STRING
    "Where the Python package csc3d is installed, relative to the prefix")
message(STATUS "csc3d Python module: ${Python3_EXECUTABLE} (${Python3_VERSION}), installs to "
               "<prefix>/${CSC3D_PYTHON_INSTALL_DIR}/csc3d")
install(TARGETS csc3d_python LIBRARY DESTINATION ${CSC3D_PYTHON_INSTALL_DIR}/csc3d)
install(FILES csc3d/__init__.py DESTINATION ${CSC3D_PYTHON_INSTALL_DIR}/csc3d)

if(CSC3D_BUILD_TESTS)
  # One CTest test per test file, each `python -m pytest` on it with the package of this build.
  file(GLOB _csc3d_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(_test IN LISTS _csc3d_python_tests)
    get_filename_component(_name ${_test} NAME_WE)
    add_test(NAME python.${_name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider python/tests/${_name}.py
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${_name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;CSC3D_CLI=$<TARGET_FILE:csc3d>")
    # the flight tests start JSBSim, as the C++ ones that hold the same lock
    if(_name STREQUAL "test_flight")
      set_tests_properties(python.${_name} PROPERTIES RESOURCE_LOCK jsbsim)
    endif()
  endforeach()
endif()

if(CSC3D_BUILD_TESTS)
  # The example runs as a test too: it plans the tour and draws it into the build directory.
  add_test(NAME python.example_01_mission
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/01_mission.py
            ${PROJECT_SOURCE_DIR}/demos/missions/tour.yaml ${CMAKE_CURRENT_BINARY_DIR}/mission_tour.png)
  set_tests_properties(python.example_01_mission PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()

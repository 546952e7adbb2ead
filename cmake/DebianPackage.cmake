# The Debian package: `cpack -G DEB` in a build directory configured with
# -DCMAKE_INSTALL_PREFIX=/usr makes csc3d_<version>_<arch>.deb of everything `cmake --install`
# puts in the prefix (the static libraries, the headers, the CMake package, the program csc3d and
# the Python module). Included from cmake/Packaging.cmake, after CSC3D_PACKAGE_HAS_<COMPONENT> is
# set. scripts/check-deb.sh builds, installs and tries it (--fresh: in a fresh Debian 12 root,
# where only Depends, build-essential and cmake are installed); docs/ompl.md describes it.
#
# Depends: the libraries are static, so a consumer of the CMake package links their dependencies
# itself: the -dev packages of what csc3dConfig.cmake finds again (Eigen3; ompl and Boost; fcl and
# yaml-cpp), for the components this build installs. The shared libraries the program and the
# Python module load are added by dpkg-shlibdeps; the module also needs the interpreter it was
# built for and NumPy.

set(CSC3D_PACKAGE_CONTACT "csc3d maintainers <maintainers@csc3d.invalid>" CACHE STRING
    "Maintainer field of the Debian package (Name <email>)")
set(CSC3D_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}" CACHE STRING
    "Homepage field of the Debian package (left out when empty)")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME csc3d)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${CSC3D_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# The long description, its lines at most 80 characters as Debian wants them.
string(CONCAT CPACK_PACKAGE_DESCRIPTION
  "A C++ library that plans 3D CSC (arc, straight, arc) paths for fixed-wing\n"
  "aircraft, each arc in its own inclined plane with that plane's minimum turn\n"
  "radius, with an OMPL state space, a world of buildings and waypoint missions.\n"
  "This package has the static libraries, their headers and the CMake package\n"
  "(find_package(csc3d)), the program csc3d and the Python 3 module csc3d.")
# The package always installs into /usr: configure with the same prefix so that GNUInstallDirs
# picks Debian's multiarch library directory and the Python module lands in /usr/lib/python3.
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
if(NOT CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  message(STATUS "csc3d Debian package: configure with -DCMAKE_INSTALL_PREFIX=/usr for `cpack -G DEB` "
                 "(this build has ${CMAKE_INSTALL_PREFIX})")
endif()

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
if(CSC3D_PACKAGE_HOMEPAGE)
  set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${CSC3D_PACKAGE_HOMEPAGE}")
endif()
find_program(CSC3D_DPKG dpkg)
if(CSC3D_DPKG)
  execute_process(COMMAND ${CSC3D_DPKG} --print-architecture
    OUTPUT_VARIABLE CPACK_DEBIAN_PACKAGE_ARCHITECTURE OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()

set(_csc3d_depends libeigen3-dev)
if(CSC3D_PACKAGE_HAS_OMPL)
  list(APPEND _csc3d_depends libompl-dev libboost-dev)
endif()
if(CSC3D_PACKAGE_HAS_GEO)
  list(APPEND _csc3d_depends libgeographiclib-dev)
endif()
if(CSC3D_PACKAGE_HAS_WORLD)
  list(APPEND _csc3d_depends libfcl-dev libyaml-cpp-dev)
endif()
if(TARGET csc3d_report)
  # include/csc3d/report/Json.h gives its results as nlohmann::json
  list(APPEND _csc3d_depends nlohmann-json3-dev)
endif()
if(TARGET csc3d_python)
  # The extension is built for one Python version (its ABI tag): that version only.
  math(EXPR _csc3d_python_next "${Python3_VERSION_MINOR} + 1")
  list(APPEND _csc3d_depends
    "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR})"
    "python3 (<< ${Python3_VERSION_MAJOR}.${_csc3d_python_next})"
    python3-numpy)
endif()
list(JOIN _csc3d_depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# `csc3d plan --plot` and `csc3d fly --plot` run gnuplot.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS gnuplot-nox)

include(CPack)

# The installed CMake package: find_package(csc3d CONFIG REQUIRED [COMPONENTS core ompl ...]) then
# link csc3d::core (the geometry core, needs Eigen), csc3d::ompl (the OMPL plugin, brings OMPL's
# include directories and libraries), csc3d::world, csc3d::world_ompl, csc3d::mission, csc3d::flight or
# csc3d::report (the
# components are listed in cmake/csc3dConfig.cmake.in; each library is made by
# csc3d_add_library(), cmake/csc3dAddLibrary.cmake). Included at the end of the top-level CMakeLists.txt,
# after every target of the export set csc3dTargets has been defined.
include(CMakePackageConfigHelpers)

set(CSC3D_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/csc3d CACHE STRING
    "Where csc3dConfig.cmake is installed, relative to the prefix")

# Which optional components this build installs (the config re-finds their dependencies:
# the libraries are static, so even private dependencies are needed at link time).
foreach(_csc3d_comp ompl geo world world_ompl mission flight flight_jsbsim report)
  string(TOUPPER ${_csc3d_comp} _csc3d_COMP)
  if(TARGET csc3d_${_csc3d_comp})
    set(CSC3D_PACKAGE_HAS_${_csc3d_COMP} TRUE)
  else()
    set(CSC3D_PACKAGE_HAS_${_csc3d_COMP} FALSE)
  endif()
endforeach()

install(EXPORT csc3dTargets
  NAMESPACE csc3d::
  FILE csc3dTargets.cmake
  DESTINATION ${CSC3D_INSTALL_CMAKEDIR})

configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/csc3dConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/csc3dConfig.cmake
  INSTALL_DESTINATION ${CSC3D_INSTALL_CMAKEDIR})

# 0.x releases: only the same minor version is compatible.
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/cmake/csc3dConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)

install(FILES
  ${PROJECT_BINARY_DIR}/cmake/csc3dConfig.cmake
  ${PROJECT_BINARY_DIR}/cmake/csc3dConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/csc3dOMPLTarget.cmake
  DESTINATION ${CSC3D_INSTALL_CMAKEDIR})

# The Debian package (cpack -G DEB): cmake/DebianPackage.cmake.
include(${PROJECT_SOURCE_DIR}/cmake/DebianPackage.cmake)

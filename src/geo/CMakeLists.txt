# csc3d::geo -- geographic coordinates and the local east-north-up frame (GeoFrame), by
# GeographicLib's LocalCartesian (Debian's libgeographiclib-dev; it stays private: the headers
# speak Eigen). Linked by its full path, which the installed package's targets carry.
find_library(CSC3D_GEOGRAPHICLIB NAMES GeographicLib REQUIRED)
find_path(CSC3D_GEOGRAPHICLIB_INCLUDE GeographicLib/LocalCartesian.hpp REQUIRED)
csc3d_add_library(NAME geo
  SOURCES
    GeoFrame.cpp
  PUBLIC_LINKS csc3d_core
  PRIVATE_LINKS ${CSC3D_GEOGRAPHICLIB})
target_include_directories(csc3d_geo PRIVATE ${CSC3D_GEOGRAPHICLIB_INCLUDE})

# csc3d::geo: the local frame against GeographicLib's own converter, CartConvert (Debian's
# geographiclib-tools), run as a separate program.
if(NOT TARGET csc3d_geo)
  return()
endif()

find_program(CSC3D_CARTCONVERT CartConvert)
csc3d_add_test(test_geo
  SOURCES test_geo_frame.cpp
  LIBS csc3d::geo)
target_compile_definitions(test_geo PRIVATE CSC3D_CARTCONVERT="${CSC3D_CARTCONVERT}")

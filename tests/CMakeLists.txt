find_package(GTest REQUIRED)
include(GoogleTest)

# csc3d_add_test(NAME SOURCES... LIBS ...): one GoogleTest binary, its tests registered with CTest.
function(csc3d_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(layer IN LISTS CSC3D_LAYERS)
  add_subdirectory(${layer})
endforeach()

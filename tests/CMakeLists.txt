find_package(GTest REQUIRED)
include(GoogleTest)

# The test main (TestMain.cpp): prints the run's seed (CSC3D_TEST_SEED, see TestSeed.h) and, in
# binaries that draw with OMPL's generator, seeds it.
add_library(csc3d_test_main STATIC TestMain.cpp)
target_link_libraries(csc3d_test_main PUBLIC GTest::gtest)
target_include_directories(csc3d_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET csc3d_ompl)
  add_library(csc3d_test_main_ompl STATIC TestMain.cpp)
  target_link_libraries(csc3d_test_main_ompl PUBLIC GTest::gtest csc3d::ompl)
  target_include_directories(csc3d_test_main_ompl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(csc3d_test_main_ompl PRIVATE CSC3D_TEST_OMPL)
endif()

# csc3d_add_test(NAME [OMPL] SOURCES... LIBS ...): one GoogleTest binary, its tests registered with
# CTest; OMPL: its tests draw with OMPL's generator, which the main seeds.
# csc3d_add_test(NAME SOURCES ... LIBS ... [OMPL] [LOCK RESOURCE]): a GoogleTest program, each test
# a CTest test; with LOCK, none of them runs beside another test holding the same resource
# (RESOURCE_LOCK), as the tests that start JSBSim, each on a port of the loopback it probes first.
function(csc3d_add_test name)
  cmake_parse_arguments(T "OMPL" "LOCK" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(T_OMPL)
    set(main csc3d_test_main_ompl)
  else()
    set(main csc3d_test_main)
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS} ${main})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  if(T_LOCK)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES RESOURCE_LOCK ${T_LOCK})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

foreach(layer IN LISTS CSC3D_LAYERS)
  add_subdirectory(${layer})
endforeach()

# README's code blocks.
add_subdirectory(docs)

# The soak program (tests/soak; scripts/soak.sh runs it long, on 100,000 pairs and more): built
# with the suite so that it follows the library, and run here on a few thousand pairs.
add_subdirectory(soak)
add_test(NAME soak.short COMMAND csc3d_soak --pairs 4000)

# libFuzzer harnesses (CSC3D_BUILD_FUZZERS=ON, Clang only). scripts/fuzz.sh builds them in
# build-fuzz and runs each for a bounded time; see the comment at the top of each harness for
# what it feeds the library and what it checks.
#
#   fuzz_solver     the CSC solver on hostile doubles
#   fuzz_arguments  the command lines of "csc3d solve" (parsed and run) and "csc3d plan" (parsed)
#   fuzz_mission    the mission YAML parser
#
# The libraries the harnesses exercise get coverage instrumentation (and, unless CSC3D_SANITIZE
# already adds them everywhere, AddressSanitizer and UndefinedBehaviorSanitizer), so a build
# directory with fuzzers is a fuzzing build: do not install from it.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "CSC3D_BUILD_FUZZERS needs Clang (libFuzzer); the fuzzers are not built with "
                  "${CMAKE_CXX_COMPILER_ID}. Configure with -DCMAKE_CXX_COMPILER=clang++.")
  return()
endif()

set(CSC3D_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(CSC3D_FUZZ_LIBRARIES csc3d_core csc3d_cli csc3d_world csc3d_mission csc3d_report)
foreach(lib IN LISTS CSC3D_FUZZ_LIBRARIES)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
    if(NOT CSC3D_SANITIZE)
      target_compile_options(${lib} PRIVATE ${CSC3D_FUZZ_SANITIZERS})
      # whatever links an instrumented library needs the sanitizer runtimes
      target_link_options(${lib} INTERFACE $<BUILD_INTERFACE:-fsanitize=address,undefined>)
    endif()
  endif()
endforeach()

# csc3d_add_fuzzer(NAME SOURCE LIBS...): one harness; its seed corpus is corpus/NAME without
# the "fuzz_" prefix, and regressions/NAME likewise.
function(csc3d_add_fuzzer name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${CSC3D_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  # replay the seed corpus, and the regression inputs, once each (no fuzzing) as tests
  string(REGEX REPLACE "^fuzz_" "" short ${name})
  add_test(NAME ${name}_corpus COMMAND ${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${short})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${short})
    add_test(NAME ${name}_regressions COMMAND ${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${short})
  endif()
endfunction()

csc3d_add_fuzzer(fuzz_solver fuzz_solver.cpp csc3d::core)
if(TARGET csc3d_cli)
  csc3d_add_fuzzer(fuzz_arguments fuzz_arguments.cpp csc3d_cli csc3d::core)
endif()
if(TARGET csc3d_mission)
  csc3d_add_fuzzer(fuzz_mission fuzz_mission.cpp csc3d::mission csc3d::world csc3d::core)
endif()

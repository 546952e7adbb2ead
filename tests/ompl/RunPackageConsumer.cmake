# Run by the CTest ompl_package_consumer (cmake -P): installs the csc3d build tree
# CSC3D_BUILD_DIR into CSC3D_PREFIX, then configures, builds and runs the project in
# CONSUMER_SOURCE_DIR (find_package(csc3d CONFIG REQUIRED)) against that prefix, and runs its
# programs.
foreach(v CSC3D_BUILD_DIR CSC3D_PREFIX CONSUMER_SOURCE_DIR CONSUMER_BINARY_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "RunPackageConsumer.cmake: ${v} is not set")
  endif()
endforeach()
if(NOT CONSUMER_CONFIG)
  set(CONSUMER_CONFIG ${CONSUMER_BUILD_TYPE})
endif()
if(NOT CONSUMER_CONFIG)
  set(CONSUMER_CONFIG Release)
endif()

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${step} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${step}: ok")
  set(LAST_OUTPUT "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${CSC3D_PREFIX}" "${CONSUMER_BINARY_DIR}")

run("install csc3d to ${CSC3D_PREFIX}"
  ${CMAKE_COMMAND} --install "${CSC3D_BUILD_DIR}" --prefix "${CSC3D_PREFIX}" --config ${CONSUMER_CONFIG})

set(compiler_arg "")
if(CONSUMER_CXX_COMPILER)
  set(compiler_arg "-DCMAKE_CXX_COMPILER=${CONSUMER_CXX_COMPILER}")
endif()
run("configure the consumer"
  ${CMAKE_COMMAND} -S "${CONSUMER_SOURCE_DIR}" -B "${CONSUMER_BINARY_DIR}"
    "-DCMAKE_PREFIX_PATH=${CSC3D_PREFIX}" "-DCMAKE_BUILD_TYPE=${CONSUMER_CONFIG}" ${compiler_arg})
run("build the consumer"
  ${CMAKE_COMMAND} --build "${CONSUMER_BINARY_DIR}" --config ${CONSUMER_CONFIG} -j2)

# run_consumer(<program> <expected output>): runs a program of the consumer, checks its output.
function(run_consumer program expected)
  find_program(consumer_${program} NAMES ${program}
    PATHS "${CONSUMER_BINARY_DIR}" "${CONSUMER_BINARY_DIR}/${CONSUMER_CONFIG}" NO_DEFAULT_PATH)
  if(NOT consumer_${program})
    message(FATAL_ERROR "the consumer program ${program} was not built")
  endif()
  run("run ${program}" "${consumer_${program}}")
  message(STATUS "${program} output:\n${LAST_OUTPUT}")
  if(NOT LAST_OUTPUT MATCHES "${expected}")
    message(FATAL_ERROR "${program} did not report '${expected}'")
  endif()
endfunction()

run_consumer(csc3d_consumer "Every edge flies clear of the buildings")
run_consumer(csc3d_world_consumer "The world check stops the path")

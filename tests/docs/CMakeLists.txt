# README's code blocks: each is compiled or run by the suite (check_readme.py says how a block is
# tied to the file or command that checks it).
add_executable(readme_core_example core_example.cpp)
target_link_libraries(readme_core_example PRIVATE csc3d::core)
add_test(NAME docs.readme_core_example COMMAND readme_core_example)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(_csc3d_readme_args --source-dir ${PROJECT_SOURCE_DIR} --build-dir ${PROJECT_BINARY_DIR})
  if(TARGET csc3d)
    list(APPEND _csc3d_readme_args --cli $<TARGET_FILE:csc3d>)
  endif()
  # The Python module's target is defined after the tests: ask at generation time.
  list(APPEND _csc3d_readme_args --python-module=$<IF:$<TARGET_EXISTS:csc3d_python>,yes,no>)
  add_test(NAME docs.readme_code_blocks
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.py ${_csc3d_readme_args})
  set_tests_properties(docs.readme_code_blocks PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()

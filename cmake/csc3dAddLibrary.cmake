# csc3d_add_library(NAME <name> [INTERFACE] [SOURCES <file>...] [PUBLIC_LINKS <lib>...]
#                   [PRIVATE_LINKS <lib>...])
#
# One library of the package: the target csc3d_<name> with the alias csc3d::<name>, exported as
# csc3d::<name> (EXPORT_NAME <name>) in the export set csc3dTargets, its file named csc3d_<name>,
# and the public include directory include/ (installed to CMAKE_INSTALL_INCLUDEDIR). INTERFACE
# makes a header-only library: no SOURCES, PUBLIC_LINKS become its interface links and
# PRIVATE_LINKS are not allowed. cmake/csc3dConfig.cmake.in lists the components a consumer can
# ask for; a new library needs its line there and in cmake/Packaging.cmake.
function(csc3d_add_library)
  cmake_parse_arguments(L "INTERFACE" "NAME" "SOURCES;PUBLIC_LINKS;PRIVATE_LINKS" ${ARGN})
  if(NOT L_NAME)
    message(FATAL_ERROR "csc3d_add_library: NAME is required")
  endif()
  if(L_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "csc3d_add_library(${L_NAME}): unknown arguments ${L_UNPARSED_ARGUMENTS}")
  endif()
  set(target csc3d_${L_NAME})

  if(L_INTERFACE)
    if(L_SOURCES OR L_PRIVATE_LINKS)
      message(FATAL_ERROR "csc3d_add_library(${L_NAME}): an INTERFACE library has no SOURCES or PRIVATE_LINKS")
    endif()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${L_NAME})
  else()
    add_library(${target} ${L_SOURCES})
    set(scope PUBLIC)
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${L_NAME} OUTPUT_NAME ${target})
  endif()
  add_library(csc3d::${L_NAME} ALIAS ${target})

  target_include_directories(${target} ${scope}
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(L_PUBLIC_LINKS)
    target_link_libraries(${target} ${scope} ${L_PUBLIC_LINKS})
  endif()
  if(L_PRIVATE_LINKS)
    target_link_libraries(${target} PRIVATE ${L_PRIVATE_LINKS})
  endif()

  install(TARGETS ${target} EXPORT csc3dTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# csc3d_ompl_link_target(<out-var> [GLOBAL])
#
# Call after find_package(ompl) (and find_package(Boost)). Sets <out-var> to the name of a target
# that carries OMPL's include directories and libraries:
#   - OMPL >= 1.7 exports the imported target ompl::ompl: that one is used;
#   - OMPL 1.5 and 1.6 only set OMPL_INCLUDE_DIRS and OMPL_LIBRARIES: they are wrapped into the
#     interface target csc3d::OMPL (with Boost's include directories, which OMPL's headers need).
#     OMPL_LIBRARIES of Debian's OMPL 1.5 also lists Boost libraries by their development
#     symlinks (libboost_serialization.so, ...), which need not be installed: entries that do not
#     exist are left out (libompl.so itself records the Boost libraries it needs).
# Both the build tree (src/ompl/CMakeLists.txt) and the installed csc3dConfig.cmake use this
# file, so csc3d::ompl links the same thing in both. GLOBAL makes the target visible to the whole
# build tree (used by the build; not needed by consumers).
# This is the only place where the OMPL version matters to CMake.
macro(csc3d_ompl_link_target _csc3d_out)
  set(_csc3d_global "")
  if("${ARGN}" STREQUAL "GLOBAL")
    set(_csc3d_global GLOBAL)
  endif()
  if(TARGET ompl::ompl)
    if(_csc3d_global)
      get_target_property(_csc3d_is_global ompl::ompl IMPORTED_GLOBAL)
      if(NOT _csc3d_is_global)
        set_target_properties(ompl::ompl PROPERTIES IMPORTED_GLOBAL TRUE)
      endif()
    endif()
    set(${_csc3d_out} ompl::ompl)
  else()
    if(NOT TARGET csc3d::OMPL)
      add_library(csc3d::OMPL INTERFACE IMPORTED ${_csc3d_global})
      set(_csc3d_ompl_includes ${OMPL_INCLUDE_DIRS})
      if(Boost_INCLUDE_DIRS)
        list(APPEND _csc3d_ompl_includes ${Boost_INCLUDE_DIRS})
      endif()
      list(REMOVE_DUPLICATES _csc3d_ompl_includes)
      set(_csc3d_ompl_libs "")
      foreach(_csc3d_lib IN LISTS OMPL_LIBRARIES)
        if(TARGET "${_csc3d_lib}")
          list(APPEND _csc3d_ompl_libs "${_csc3d_lib}")
        elseif(IS_ABSOLUTE "${_csc3d_lib}")
          if(EXISTS "${_csc3d_lib}")
            list(APPEND _csc3d_ompl_libs "${_csc3d_lib}")
          endif()
        elseif(_csc3d_lib)
          find_library(_csc3d_found_${_csc3d_lib} NAMES ${_csc3d_lib})
          if(_csc3d_found_${_csc3d_lib})
            list(APPEND _csc3d_ompl_libs "${_csc3d_found_${_csc3d_lib}}")
          endif()
        endif()
      endforeach()
      set_target_properties(csc3d::OMPL PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${_csc3d_ompl_includes}"
        INTERFACE_LINK_LIBRARIES "${_csc3d_ompl_libs}")
    endif()
    set(${_csc3d_out} csc3d::OMPL)
  endif()
endmacro()

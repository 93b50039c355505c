# armando_add_plugin(NAME SOURCES a.cpp b.cpp ... [OUTPUT_DIRECTORY DIR])
# Builds a plugin shared library against the framework (Release flags when no build type is
# set). Works in the armando tree and out of
# tree after find_package(armando). Symbols are hidden except the plugin entry points.
function(armando_add_plugin name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY" "SOURCES" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  if(TARGET armando_framework)
    target_link_libraries(${name} PRIVATE armando_framework)
  else()
    target_link_libraries(${name} PRIVATE armando::armando_framework)
  endif()
  set_target_properties(${name} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                                           VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  # A plugin is hot code: configured without a build type (the usual first try out of
  # tree), it gets the Release flags rather than none.
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    separate_arguments(release_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS_RELEASE}")
    target_compile_options(${name} PRIVATE ${release_flags})
  endif()
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  elseif(DEFINED ARMANDO_PLUGIN_BUILD_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARMANDO_PLUGIN_BUILD_DIR}")
  endif()
  if(TARGET armando_plugins)
    add_dependencies(armando_plugins ${name})
  endif()
  if(DEFINED ARMANDO_PLUGIN_INSTALL_DIR)
    install(TARGETS ${name} LIBRARY DESTINATION "${ARMANDO_PLUGIN_INSTALL_DIR}")
  endif()
endfunction()

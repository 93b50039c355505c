# Plugin loading: broken libraries for the error tests, and the out-of-tree example plugin
# built with find_package(armando) against this build tree.
set(ARMANDO_BAD_PLUGIN_DIR "${CMAKE_BINARY_DIR}/tests/bad_plugins")
foreach(bad not_a_plugin wrong_abi_plugin)
  add_library(${bad} MODULE "${CMAKE_CURRENT_SOURCE_DIR}/plugin/${bad}.cpp")
  target_link_libraries(${bad} PRIVATE armando_framework)
  set_target_properties(${bad} PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY "${ARMANDO_BAD_PLUGIN_DIR}")
  add_dependencies(integration_plugin_loading_test ${bad})
endforeach()
target_compile_definitions(integration_plugin_loading_test PRIVATE
  ARMANDO_BAD_PLUGIN_DIR="${ARMANDO_BAD_PLUGIN_DIR}"
  ARMANDO_EXAMPLE_DIR="${CMAKE_SOURCE_DIR}/docs/examples/tait_eos"
  ARMANDO_EXAMPLE_BUILD="${CMAKE_BINARY_DIR}/tests/example_plugin")


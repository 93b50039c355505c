# Plugin loading: broken libraries for the error tests, and the out-of-tree example plugin
# built with find_package(armando) against this build tree.
set(ARMANDO_BAD_PLUGIN_DIR "${CMAKE_BINARY_DIR}/tests/bad_plugins")
foreach(bad not_a_plugin wrong_abi_plugin material_term_plugin)
  add_library(${bad} MODULE "${CMAKE_CURRENT_SOURCE_DIR}/plugin/${bad}.cpp")
  target_link_libraries(${bad} PRIVATE armando_framework)
  set_target_properties(${bad} PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY "${ARMANDO_BAD_PLUGIN_DIR}")
  add_dependencies(integration_plugin_loading_test ${bad})
  add_dependencies(integration_check_describe_test ${bad})
endforeach()
target_compile_definitions(integration_check_describe_test PRIVATE
  ARMANDO_BAD_PLUGIN_DIR="${ARMANDO_BAD_PLUGIN_DIR}")
target_compile_definitions(integration_plugin_loading_test PRIVATE
  ARMANDO_BAD_PLUGIN_DIR="${ARMANDO_BAD_PLUGIN_DIR}"
  ARMANDO_EXAMPLE_DIR="${CMAKE_SOURCE_DIR}/docs/examples/tait_eos"
  ARMANDO_EXAMPLE_BUILD="${CMAKE_BINARY_DIR}/tests/example_plugin")


# An installed armando runs from its prefix: library found through RPATH, plugins from
# <prefix>/lib/armando/plugins only (never also the build tree's).
set(_prefix "${CMAKE_BINARY_DIR}/tests/install_prefix")
add_test(NAME install_prefix_runs_a_case
  COMMAND bash -c "rm -rf '${_prefix}' && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix '${_prefix}' > /dev/null && '${_prefix}/bin/armando' plugins > '${_prefix}/plugins.txt' && grep -q '${_prefix}/lib/armando/plugins/libarmando_eos.so' '${_prefix}/plugins.txt' && ! grep -q '${ARMANDO_PLUGIN_BUILD_DIR}' '${_prefix}/plugins.txt' && '${_prefix}/bin/armando' run '${CMAKE_SOURCE_DIR}/configs/sod.yaml' --quiet --output '${_prefix}/sod' && test -f '${_prefix}/sod/sod_000040.csv'")
set_tests_properties(install_prefix_runs_a_case PROPERTIES LABELS integration TIMEOUT 300)

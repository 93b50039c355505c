# The heating rule and the deposited-energy total (tests/integration/heating_supply_test.cpp)
# need a source that adds power: a small test plugin, loaded by path from the test cases.
set(ARMANDO_TEST_PLUGIN_DIR "${CMAKE_BINARY_DIR}/tests/test_plugins")
add_library(test_power_source MODULE "${CMAKE_CURRENT_SOURCE_DIR}/heating/test_power_source.cpp")
target_link_libraries(test_power_source PRIVATE armando_framework)
set_target_properties(test_power_source PROPERTIES PREFIX "lib"
  LIBRARY_OUTPUT_DIRECTORY "${ARMANDO_TEST_PLUGIN_DIR}")
armando_warnings(test_power_source)
add_dependencies(integration_heating_supply_test test_power_source)
target_compile_definitions(integration_heating_supply_test PRIVATE
  ARMANDO_TEST_POWER_SOURCE="${ARMANDO_TEST_PLUGIN_DIR}/libtest_power_source.so")

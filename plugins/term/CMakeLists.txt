file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
armando_add_plugin(armando_term SOURCES ${sources})
# The heating term warns through the process-wide logger the framework configures.
target_link_libraries(armando_term PRIVATE spdlog::spdlog)

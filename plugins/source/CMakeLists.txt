file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
armando_add_plugin(armando_source SOURCES ${sources})
target_link_libraries(armando_source PRIVATE spdlog::spdlog)

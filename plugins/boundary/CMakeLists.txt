file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
armando_add_plugin(armando_boundary SOURCES ${sources})

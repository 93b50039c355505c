# Strength models (deviatoric stress of solids): one model per file.
file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
armando_add_plugin(armando_strength SOURCES ${sources})

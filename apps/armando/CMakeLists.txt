# The armando command. Each subcommand lives in its own cmd_*.cpp.
file(GLOB ARMANDO_APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(armando ${ARMANDO_APP_SOURCES})
target_link_libraries(armando PRIVATE armando_framework yaml-cpp spdlog::spdlog)
armando_warnings(armando)
set_target_properties(armando PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
install(TARGETS armando RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

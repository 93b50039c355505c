# The armando command. Each subcommand lives in its own cmd_*.cpp.
file(GLOB ARMANDO_APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(armando ${ARMANDO_APP_SOURCES})
target_link_libraries(armando PRIVATE armando_framework yaml-cpp spdlog::spdlog)
armando_warnings(armando)
set_target_properties(armando PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
install(TARGETS armando RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# armando validate: the build tree's executable reads the suite from this source tree; an
# installed one from share/armando (the suite, its scripts and the configs it runs).
set(ARMANDO_VALIDATION_PYTHON /usr/bin/python3 CACHE FILEPATH "Python used by the validation scripts")
set_source_files_properties(cmd_validate.cpp PROPERTIES COMPILE_DEFINITIONS
  "ARMANDO_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";ARMANDO_DEFAULT_PYTHON=\"${ARMANDO_VALIDATION_PYTHON}\"")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/validation" "${PROJECT_SOURCE_DIR}/configs"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/armando"
  PATTERN "__pycache__" EXCLUDE PATTERN "report" EXCLUDE)

# cmake --install puts armando.snapshots where a Python finds it with PYTHONPATH set to
# <prefix>/${ARMANDO_PYTHON_INSTALL_DIR}, away from the source tree.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} --component python
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
file(GLOB_RECURSE found ${PREFIX}/snapshots.py)
if(NOT found)
  message(FATAL_ERROR "no armando/snapshots.py under ${PREFIX}")
endif()
get_filename_component(pkg ${found} DIRECTORY)
get_filename_component(site ${pkg} DIRECTORY)
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site}
                ${PYTHON} -c "import armando.snapshots as s; print(s.__file__)"
                WORKING_DIRECTORY ${PREFIX} RESULT_VARIABLE rc OUTPUT_VARIABLE where)
if(NOT rc EQUAL 0 OR NOT where MATCHES "^${site}")
  message(FATAL_ERROR "import armando.snapshots from ${site} failed (${rc}): ${where}")
endif()
message(STATUS "armando.snapshots installed at ${where}")

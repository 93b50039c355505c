# The Python package armando (armando.snapshots: output files into numpy arrays) and the
# render script, installed as component "python". Point PYTHONPATH at
# <prefix>/${ARMANDO_PYTHON_INSTALL_DIR} to import it; in the source tree, python/ works.
set(ARMANDO_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/site-packages" CACHE STRING
    "where the armando Python package is installed, relative to the prefix")
install(DIRECTORY armando DESTINATION "${ARMANDO_PYTHON_INSTALL_DIR}" COMPONENT python
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(PROGRAMS "${CMAKE_SOURCE_DIR}/scripts/render.py" DESTINATION "${CMAKE_INSTALL_BINDIR}"
        RENAME armando-render COMPONENT python)

# Output writers: ensight, hdf5 (+ XDMF), csv, vtu (+ pvd). HDF5 work goes through the framework's
# armando/io functions, so this library needs no HDF5 of its own.
file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
armando_add_plugin(armando_writer SOURCES ${sources})

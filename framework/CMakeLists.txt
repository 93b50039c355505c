# libarmando_framework: interfaces, registry, loader, config, setup, simulation loop, I/O.
# It never names a concrete model and links no plugin.
file(GLOB_RECURSE ARMANDO_FRAMEWORK_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(armando_framework SHARED ${ARMANDO_FRAMEWORK_SOURCES})
add_library(armando::armando_framework ALIAS armando_framework)
target_include_directories(armando_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(armando_framework
  PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen
  PRIVATE yaml-cpp spdlog::spdlog ${HDF5_C_LIBRARIES} CGAL::CGAL ${CMAKE_DL_LIBS})
target_include_directories(armando_framework SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(armando_framework PRIVATE
  ARMANDO_PLUGIN_BUILD_DIR="${ARMANDO_PLUGIN_BUILD_DIR}"
  ARMANDO_PLUGIN_INSTALL_SUBDIR="${ARMANDO_PLUGIN_INSTALL_DIR}")
# yaml-cpp is part of the public interface (Params::from_yaml takes a YAML::Node).
target_link_libraries(armando_framework PUBLIC yaml-cpp)
if(ARMANDO_MPI)
  target_link_libraries(armando_framework PRIVATE MPI::MPI_CXX)
  target_compile_definitions(armando_framework PRIVATE ARMANDO_HAVE_MPI=1)
endif()
armando_warnings(armando_framework)
set_target_properties(armando_framework PROPERTIES OUTPUT_NAME armando_framework
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
install(TARGETS armando_framework EXPORT armandoTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/armando DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The neighbour block's r = sqrt(r^2) loop vectorises only without errno (r^2 >= 0 there) and
# without CGAL's -frounding-math (no exact predicates in that file).
set_source_files_properties(src/neighbours.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-rounding-math")

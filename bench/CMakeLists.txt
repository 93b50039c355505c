# Google Benchmark micro-benchmarks: each bench/*_bench.cpp is one executable in build/bench/.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(src ${bench_sources})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE armando_framework benchmark::benchmark yaml-cpp)
  target_compile_definitions(${stem} PRIVATE ARMANDO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ARMANDO_PLUGIN_DIR="${ARMANDO_PLUGIN_BUILD_DIR}")
  add_dependencies(${stem} armando_plugins)
  armando_warnings(${stem})
  set_target_properties(${stem} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
endforeach()

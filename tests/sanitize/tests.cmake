# The mesh readers face user files: their malformed-input tests also run under AddressSanitizer
# and UndefinedBehaviorSanitizer in every test run (a full sanitizer build is
# -DARMANDO_SANITIZE=ON; this target keeps the check in the default suite at small cost).
if(NOT ARMANDO_SANITIZE)
  set(readers gmsh_reader.cpp mesh.cpp nastran_cards.cpp nastran_numbers.cpp nastran_reader.cpp
              read_mesh.cpp)
  list(TRANSFORM readers PREPEND "${CMAKE_SOURCE_DIR}/framework/src/geometry/")
  add_executable(sanitize_mesh_readers_test
    "${CMAKE_CURRENT_SOURCE_DIR}/unit/geometry_bad_meshes_test.cpp" ${readers}
    "${CMAKE_SOURCE_DIR}/framework/src/error.cpp" "${CMAKE_SOURCE_DIR}/framework/src/particles.cpp")
  target_include_directories(sanitize_mesh_readers_test PRIVATE
    "${CMAKE_SOURCE_DIR}/framework/include" "${CMAKE_CURRENT_SOURCE_DIR}/unit"
    "${CMAKE_CURRENT_SOURCE_DIR}/support")
  target_compile_options(sanitize_mesh_readers_test PRIVATE -O1 -g -fsanitize=address,undefined
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(sanitize_mesh_readers_test PRIVATE -fsanitize=address,undefined)
  target_link_libraries(sanitize_mesh_readers_test PRIVATE GTest::gtest GTest::gtest_main)
  target_compile_definitions(sanitize_mesh_readers_test PRIVATE
    ARMANDO_SOURCE_DIR="${CMAKE_SOURCE_DIR}" ARMANDO_BINARY_DIR="${CMAKE_BINARY_DIR}"
    ARMANDO_APP="$<TARGET_FILE:armando>" ARMANDO_TEST_MESHES="${ARMANDO_TEST_MESHES}"
    ARMANDO_PLUGIN_DIR="${ARMANDO_PLUGIN_BUILD_DIR}")
  add_dependencies(sanitize_mesh_readers_test armando_test_meshes)
  gtest_discover_tests(sanitize_mesh_readers_test TEST_PREFIX "asan." PROPERTIES LABELS unit
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1" DISCOVERY_TIMEOUT 60)

  # The FLUKA USRBIN reader likewise (its malformed-file and round-trip tests).
  set(usrbin_sources fluka/usrbin.cpp fluka/usrbin_binary.cpp fluka/usrbin_text.cpp
                     fluka/usrbin_write.cpp fluka/binned_field.cpp geometry/nastran_numbers.cpp
                     io/atomic_file.cpp error.cpp)
  list(TRANSFORM usrbin_sources PREPEND "${CMAKE_SOURCE_DIR}/framework/src/")
  add_executable(sanitize_usrbin_reader_test
    "${CMAKE_CURRENT_SOURCE_DIR}/unit/fluka_usrbin_test.cpp" ${usrbin_sources})
  target_include_directories(sanitize_usrbin_reader_test PRIVATE
    "${CMAKE_SOURCE_DIR}/framework/include" "${CMAKE_SOURCE_DIR}/framework/src/fluka"
    "${CMAKE_CURRENT_SOURCE_DIR}/support")
  target_compile_options(sanitize_usrbin_reader_test PRIVATE -O1 -g -fsanitize=address,undefined
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(sanitize_usrbin_reader_test PRIVATE -fsanitize=address,undefined)
  target_link_libraries(sanitize_usrbin_reader_test PRIVATE GTest::gtest GTest::gtest_main)
  gtest_discover_tests(sanitize_usrbin_reader_test TEST_PREFIX "asan." PROPERTIES LABELS unit
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1" DISCOVERY_TIMEOUT 60)
endif()

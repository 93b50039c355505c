# libFuzzer targets for the Nastran and USRBIN readers; only with clang and -DARMANDO_FUZZ=ON, never in the
# default build. The reader's sources are compiled into the target itself so that libFuzzer
# sees their coverage. Run: build/tests/fuzz/nastran_reader_fuzz -max_total_time=60 CORPUS
# (usrbin_reader_fuzz likewise; seed it with tests' USRBIN files, binary and text).
option(ARMANDO_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(ARMANDO_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(root "${CMAKE_SOURCE_DIR}/framework")
  add_executable(nastran_reader_fuzz
    "${CMAKE_CURRENT_LIST_DIR}/nastran_reader_fuzz.cpp"
    "${root}/src/geometry/nastran_reader.cpp" "${root}/src/geometry/nastran_cards.cpp"
    "${root}/src/geometry/nastran_numbers.cpp" "${root}/src/geometry/mesh.cpp"
    "${root}/src/error.cpp")
  target_include_directories(nastran_reader_fuzz PRIVATE "${root}/include" "${root}/src/geometry")
  target_compile_options(nastran_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
  target_link_options(nastran_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(nastran_reader_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    "${CMAKE_BINARY_DIR}/tests/fuzz")
  add_executable(usrbin_reader_fuzz
    "${CMAKE_CURRENT_LIST_DIR}/usrbin_reader_fuzz.cpp"
    "${root}/src/fluka/usrbin.cpp" "${root}/src/fluka/usrbin_binary.cpp"
    "${root}/src/fluka/usrbin_text.cpp" "${root}/src/fluka/binned_field.cpp"
    "${root}/src/geometry/nastran_numbers.cpp" "${root}/src/error.cpp")
  target_include_directories(usrbin_reader_fuzz PRIVATE "${root}/include" "${root}/src/fluka")
  target_compile_options(usrbin_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
  target_link_options(usrbin_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(usrbin_reader_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    "${CMAKE_BINARY_DIR}/tests/fuzz")
elseif(ARMANDO_FUZZ)
  message(WARNING "ARMANDO_FUZZ needs clang; no fuzz targets built")
endif()

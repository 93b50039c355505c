# The plugin guide's code compiles as written: every ```cpp block of docs/plugin-guide.md is
# extracted at configure time into build/tests/guide_snippets/guide_snippet_<n>.cpp and
# built as a plugin library; plugin_guide_snippets_load loads each one into armando.
set(guide "${CMAKE_SOURCE_DIR}/docs/plugin-guide.md")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${guide}")
file(READ "${guide}" rest)
set(snippet_dir "${CMAKE_BINARY_DIR}/tests/guide_snippets")
set(snippet_libs "")
set(n 0)
# Walk the text (a CMake list would split the code at its semicolons).
while(TRUE)
  string(FIND "${rest}" "```cpp\n" open)
  if(open EQUAL -1)
    break()
  endif()
  math(EXPR open "${open} + 7")
  string(SUBSTRING "${rest}" ${open} -1 rest)
  string(FIND "${rest}" "```" close)
  string(SUBSTRING "${rest}" 0 ${close} code)
  string(SUBSTRING "${rest}" ${close} -1 rest)
  string(SUBSTRING "${rest}" 3 -1 rest)
  math(EXPR n "${n} + 1")
  set(src "${snippet_dir}/guide_snippet_${n}.cpp")
  file(CONFIGURE OUTPUT "${src}" CONTENT "// Extracted from docs/plugin-guide.md, block ${n}.\n${code}" @ONLY)
  add_library(guide_snippet_${n} MODULE "${src}")
  target_link_libraries(guide_snippet_${n} PRIVATE armando_framework)
  set_target_properties(guide_snippet_${n} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY "${snippet_dir}")
  armando_warnings(guide_snippet_${n})
  list(APPEND snippet_libs "${snippet_dir}/libguide_snippet_${n}.so")
endwhile()
if(n LESS 2)
  message(FATAL_ERROR "docs/plugin-guide.md: expected its two cpp blocks, found ${n}")
endif()
# `armando plugins --plugin LIB` loads a library beside the built-in ones and lists its models.
set(load_cmd "")
foreach(lib IN LISTS snippet_libs)
  string(APPEND load_cmd "'$<TARGET_FILE:armando>' plugins --plugin '${lib}' | grep -qF '${lib}' && ")
endforeach()
add_test(NAME plugin_guide_snippets_load COMMAND bash -c "${load_cmd}true")
set_tests_properties(plugin_guide_snippets_load PROPERTIES LABELS unit)

# The user documentation names only what a clone has.
add_test(NAME docs_name_only_repository_paths
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/docs/check_doc_paths.py" "${CMAKE_SOURCE_DIR}")
set_tests_properties(docs_name_only_repository_paths PROPERTIES LABELS unit)

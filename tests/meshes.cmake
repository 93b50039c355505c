# The test meshes: the .geo scripts of tests/data/meshes meshed by gmsh at build time into
# build/test-meshes (Nastran free and small field, as users' files come), so no test reads
# outside the repository. Without gmsh the tests that need them skip and say so.
find_program(ARMANDO_GMSH gmsh)
set(ARMANDO_TEST_MESHES "${CMAKE_BINARY_DIR}/test-meshes")
set(mesh_outputs "")
if(ARMANDO_GMSH)
  # output name : .geo script : dimension : Mesh.BdfFieldFormat (0 free, 1 small field)
  foreach(entry IN ITEMS "unit_cube_free:cube:3:0" "cylinder_d2_l8_free:cylinder_d2_l8:3:0"
                         "cylinder_d2_l8_small:cylinder_d2_l8:3:1" "disc_r1_free:disc_r1:2:0")
    string(REPLACE ":" ";" f "${entry}")
    list(GET f 0 name)
    list(GET f 1 geo)
    list(GET f 2 dim)
    list(GET f 3 field)
    set(out "${ARMANDO_TEST_MESHES}/${name}.bdf")
    set(src "${CMAKE_SOURCE_DIR}/tests/data/meshes/${geo}.geo")
    add_custom_command(OUTPUT "${out}"
      COMMAND "${CMAKE_COMMAND}" -E make_directory "${ARMANDO_TEST_MESHES}"
      COMMAND "${ARMANDO_GMSH}" "${src}" -${dim} -v 0 -format bdf
              -setnumber Mesh.BdfFieldFormat ${field} -o "${out}.tmp"
      COMMAND "${CMAKE_COMMAND}" -E rename "${out}.tmp" "${out}"
      DEPENDS "${src}" COMMENT "gmsh: test mesh ${name}.bdf" VERBATIM)
    list(APPEND mesh_outputs "${out}")
  endforeach()
else()
  message(WARNING "gmsh not found: the mesh tests will skip (scripts/setup.sh installs it)")
endif()
add_custom_target(armando_test_meshes ALL DEPENDS ${mesh_outputs})

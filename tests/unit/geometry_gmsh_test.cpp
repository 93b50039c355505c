// gmsh .msh 4.1 reader, on meshes gmsh makes at test time.
#include <gtest/gtest.h>

#include "armando/geometry/gmsh_reader.hpp"
#include "armando/geometry/nastran_reader.hpp"
#include "armando/geometry/read_mesh.hpp"
#include "geometry_test_support.hpp"

namespace {

using namespace armando::geometry;

TEST(GeometryGmsh, ReadsATetInMemory) {
  const Mesh m = parse_gmsh(
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$PhysicalNames\n1\n3 5 \"a name with spaces\"\n$EndPhysicalNames\n"
      "$Entities\n0 0 0 1\n9 0 0 0 1 1 1 1 5 0\n$EndEntities\n"
      "$Nodes\n1 4 10 13\n3 9 0 4\n10\n11\n12\n13\n"
      "0 0 0\n1 0 0\n0 0 1\n0 1 0\n$EndNodes\n"
      "$Elements\n1 1 7 7\n3 9 4 1\n7 10 11 12 13\n$EndElements\n",
      "mem.msh");
  ASSERT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.tet_property[0], 5);  // the physical tag, not the entity tag 9
  EXPECT_EQ(m.inverted_tets, 1u);   // written with negative volume
  EXPECT_NEAR(mesh_volume(m), 1.0 / 6, 1e-15);
}

TEST(GeometryGmsh, MshAndBdfOfTheSameMeshAgree) {
  GEOMTEST_NEED_GMSH();
  const Mesh msh = read_mesh(geomtest::gmsh_mesh("cylinder", ".msh"));
  const Mesh bdf =
      read_mesh(geomtest::gmsh_mesh("cylinder", ".bdf", 3, "-setnumber Mesh.BdfFieldFormat 2"));
  EXPECT_EQ(msh.tets.size(), bdf.tets.size());
  EXPECT_EQ(msh.nodes.size(), bdf.nodes.size());
  EXPECT_NEAR(mesh_volume(msh), mesh_volume(bdf), 1e-6 * mesh_volume(msh));
  EXPECT_NEAR(mesh_volume(msh), 4 * M_PI, 0.02 * 4 * M_PI);  // inscribed polyhedron
}

TEST(GeometryGmsh, SecondOrderTetsKeepTheirCorners) {
  GEOMTEST_NEED_GMSH();
  const Mesh linear = read_mesh(geomtest::gmsh_mesh("cube", ".msh"));
  const auto path = geomtest::scratch() / "cube2.msh";
  const std::string cmd = "gmsh '" + (geomtest::data_dir() / "cube.geo").string() +
                          "' -3 -order 2 -v 0 -format msh41 -o '" + path.string() +
                          "' > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Mesh quadratic = read_mesh(path);
  EXPECT_EQ(quadratic.tets.size(), linear.tets.size());
  EXPECT_GT(quadratic.nodes.size(), linear.nodes.size());
  EXPECT_NEAR(mesh_volume(quadratic), 1.0, 1e-12);
}

TEST(GeometryGmsh, PhysicalSurfaceTagsAreKept) {
  GEOMTEST_NEED_GMSH();
  const Mesh m = read_mesh(geomtest::gmsh_mesh("sphere", ".msh"));
  ASSERT_FALSE(m.tris.empty());
  for (int p : m.tri_property) EXPECT_EQ(p, 2);
  for (int p : m.tet_property) EXPECT_EQ(p, 1);
  EXPECT_EQ(m.dim(), 3);
}

TEST(GeometryGmsh, TwoDimensionalDisc) {
  GEOMTEST_NEED_GMSH();
  const auto path = geomtest::scratch() / "disc.msh";
  const std::string cmd = "gmsh '" + (geomtest::data_dir() / "disc_r1.geo").string() +
                          "' -2 -v 0 -format msh41 -o '" + path.string() + "' > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Mesh m = read_mesh(path);
  EXPECT_EQ(m.dim(), 2);
  // Inscribed polygon: just under pi; and the same mesh as gmsh's Nastran output of the disc.
  EXPECT_LT(mesh_volume(m), M_PI);
  EXPECT_GT(mesh_volume(m), 0.98 * M_PI);
  GEOMTEST_NEED_BUILT_MESH(bdf, "disc_r1_free");
  EXPECT_NEAR(mesh_volume(m), mesh_volume(read_mesh(bdf)), 1e-5);
}

}  // namespace

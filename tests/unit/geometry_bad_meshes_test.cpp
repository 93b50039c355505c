// Malformed mesh files: each gives an InputError naming file and line, never a crash.
#include <gtest/gtest.h>

#include <random>

#include "armando/error.hpp"
#include "armando/geometry/gmsh_reader.hpp"
#include "armando/geometry/nastran_reader.hpp"
#include "armando/geometry/read_mesh.hpp"
#include "geometry_test_support.hpp"

namespace {

using namespace armando::geometry;

struct BadFile {
  const char* name;
  int line;          // expected line in the message
  const char* says;  // expected words of the message
};

const BadFile kCorpus[] = {
    {"missing_grid.bdf", 7, "CTETRA 2 names GRID 99, which the file does not define"},
    {"truncated_card.bdf", 6, "GRID 5: X2 (field 5) is missing"},
    {"truncated_large_field.bdf", 4, "GRID 2: X3 (field 6) is missing"},
    {"truncated_tet10.bdf", 6, "CTETRA 1 has 6 nodes"},
    {"bad_number.bdf", 4, "GRID 3: X2 (field 5) '1.O' is not a real number"},
    {"bad_element_id.bdf", 6, "EID (field 2) '1.5' is not a positive integer"},
    {"degenerate_tet.bdf", 8, "CTETRA 2 is degenerate"},
    {"repeated_node.bdf", 6, "CTETRA 1 is degenerate"},
    {"duplicate_grid.bdf", 6, "GRID 2 is defined twice (first on line 3)"},
    {"coordinate_system.bdf", 2, "coordinate system CP = 3"},
    {"continuation_first.bdf", 1, "continuation line with no card before it"},
    {"no_elements.bdf", 6, "no CTETRA, CTRIA3 or CQUAD4 cards"},
    {"empty.bdf", 1, "holds no bulk data cards"},
    {"comments_only.bdf", 1, "holds no bulk data cards"},
    {"binary_junk.bdf", 1, "is not text"},
    {"text_junk.bdf", 1, "is not a Nastran card name"},
    {"empty.msh", 1, "the file is empty"},
    {"old_version.msh", 2, "version 2.2 is not supported"},
    {"binary_format.msh", 2, "binary .msh files are not supported"},
    {"truncated_nodes.msh", 14, "truncated file?"},
    {"missing_node.msh", 19, "element 1 names node 7"},
    {"bad_number.msh", 14, "'x'"},
};

TEST(GeometryBadMeshes, EachFileGivesAnInputErrorNamingFileAndLine) {
  for (const auto& bad : kCorpus) {
    const auto path = geomtest::data_dir() / "bad" / bad.name;
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    try {
      read_mesh(path);
      ADD_FAILURE() << bad.name << " was accepted";
    } catch (const armando::InputError& e) {
      const std::string msg = e.what();
      const std::string where = path.string() + ":" + std::to_string(bad.line) + ":";
      EXPECT_EQ(msg.rfind(where, 0), 0u) << bad.name << ": " << msg;
      EXPECT_NE(msg.find(bad.says), std::string::npos) << bad.name << ": " << msg;
    }
  }
}

TEST(GeometryBadMeshes, MissingFileAndUnknownExtension) {
  EXPECT_THROW(read_mesh(geomtest::data_dir() / "bad/does_not_exist.bdf"), armando::InputError);
  EXPECT_THROW(read_mesh(geomtest::data_dir() / "cube.geo"), armando::InputError);
  EXPECT_THROW(read_mesh(geomtest::data_dir()), armando::InputError);
}

// Cut and scrambled copies of real files: the readers either succeed or throw InputError.
TEST(GeometryBadMeshes, MutatedFilesNeverCrash) {
  GEOMTEST_NEED_BUILT_MESH(cube, "unit_cube_free");
  const std::string bdf = geomtest::read_text(cube);
  const std::string small = geomtest::read_text(geomtest::built_mesh("cylinder_d2_l8_small"));
  std::mt19937 rng(12345);
  int errors = 0, accepted = 0;
  auto attempt = [&](const std::string& text, bool msh) {
    try {
      if (msh)
        parse_gmsh(text, "mutant.msh");
      else
        parse_nastran(text, "mutant.bdf", NastranOptions{false});
      ++accepted;
    } catch (const armando::InputError&) {
      ++errors;
    }
  };
  const std::string chars = "0123456789.,+-*$ \nEDGRIDCTETRA\t";
  for (int k = 0; k < 300; ++k) {
    const std::string& base = k % 2 ? bdf : small;
    std::string t = base.substr(0, rng() % base.size());  // truncated
    attempt(t, false);
    t = base;
    for (int f = 0; f < 5; ++f) t[rng() % t.size()] = chars[rng() % chars.size()];
    attempt(t, false);
  }
  // A small msh made here, so the test needs no gmsh.
  const std::string msh =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 4\n"
      "$EndElements\n";
  accepted = 0;
  attempt(msh, true);
  EXPECT_EQ(accepted, 1);
  for (int k = 0; k < 300; ++k) {
    std::string t = msh.substr(0, rng() % msh.size());
    attempt(t, true);
    t = msh;
    for (int f = 0; f < 3; ++f) t[rng() % t.size()] = "0123456789 \n$-."[rng() % 15];
    attempt(t, true);
  }
  EXPECT_GT(errors, 100);
}

}  // namespace

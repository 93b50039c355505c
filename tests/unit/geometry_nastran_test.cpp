// Nastran bulk data reader: field formats, numbers, cards, and meshes gmsh writes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "armando/error.hpp"
#include "armando/geometry/nastran_reader.hpp"
#include "geometry_test_support.hpp"

namespace {

using namespace armando::geometry;
namespace fs = std::filesystem;

constexpr double kTol = 1e-12;

TEST(GeometryNastranNumbers, AcceptsEveryRealFormOfTheGuide) {
  const std::pair<const char*, double> cases[] = {
      {"7.0", 7.0},    {".7E1", 7.0},     {"0.7+1", 7.0},     {".70+1", 7.0},
      {"7.E+0", 7.0},  {"70.-1", 7.0},    {"1.5D-3", 1.5e-3}, {"-1.5-3", -1.5e-3},
      {"1.5+3", 1500}, {"1.5-3", 1.5e-3}, {"8", 8.0},         {" -2.4E-16 ", -2.4e-16},
      {"+3.5", 3.5},   {"1.5d+2", 150},   {"0.00E+00", 0.0},  {"-.5", -0.5}};
  for (const auto& [text, value] : cases) {
    const auto v = parse_nastran_real(text);
    ASSERT_TRUE(v.has_value()) << text;
    EXPECT_NEAR(*v, value, 1e-12 * std::abs(value)) << text;
  }
}

TEST(GeometryNastranNumbers, RefusesWhatIsNotANumber) {
  for (const char* text : {"", "abc", "1.2.3", "inf", "nan", "1-", "--1", "1.5E", "0x10", "1 2",
                           "+", "-", "1.5-3-3", "E5"})
    EXPECT_FALSE(parse_nastran_real(text).has_value()) << text;
  EXPECT_EQ(parse_nastran_integer("12"), 12);
  EXPECT_EQ(parse_nastran_integer("+12"), 12);
  EXPECT_EQ(parse_nastran_integer(" -3 "), -3);
  EXPECT_FALSE(parse_nastran_integer("1.0").has_value());
  EXPECT_FALSE(parse_nastran_integer("12a").has_value());
  EXPECT_FALSE(parse_nastran_integer("").has_value());
}

// One tetrahedron, written in each field format.
const char* kFree =
    "$ free field, ANSYS Workbench style\n"
    "GRID,1,,0.0,0.0,0.0\n"
    "GRID,2,,1.0,0.0,0.0\n"
    "GRID,3,,0.,1.,0.   $ trailing comment\n"
    "GRID,4,0,0.0,0.0,1.0\n"
    "CTETRA,10,7,1,2,3,4\n"
    "ENDDATA\n";

const char* kSmall =
    "$ small field, numbers packed as gmsh writes them\n"
    "GRID    1       0       0.00E+000.00E+000.00E+00\n"
    "GRID    2       0       1.000000-2.4E-160.00E+00\n"
    "GRID    3               0.      1.      0.\n"
    "GRID    4       0       0.0     0.0     1.0\n"
    "CTETRA  10      7       1       2       3       4       \n"
    "ENDDATA\n";

const char* kLarge =
    "GRID*   1               0               0               0\n"
    "*       0\n"
    "GRID*   2               0               1               -2.4492936E-16  \n"
    "*       0               \n"
    "GRID*   3                               0.0             1.0\n"
    "*       0.0\n"
    "GRID*   4               0               0.0             0.0\n"
    "*       1.0D+0\n"
    "CTETRA  10      7       1       2       3       4\n"
    "ENDDATA\n";

const char* kLargeFree =
    "GRID*,1,,0.0,0.0\n"
    "*,0.0\n"
    "GRID*,2,,1.0,0.0\n"
    "*,0.0\n"
    "GRID*,3,,0.0,1.0\n"
    "*,0.0\n"
    "GRID*,4,,0.0,0.0\n"
    "*,1.0\n"
    "CTETRA,10,7,1,2,3,4\n";

TEST(GeometryNastran, ReadsOneTetInEveryFieldFormat) {
  for (const char* text : {kFree, kSmall, kLarge, kLargeFree}) {
    const Mesh m = parse_nastran(text, "t.bdf");
    ASSERT_EQ(m.nodes.size(), 4u) << text;
    ASSERT_EQ(m.tets.size(), 1u) << text;
    EXPECT_EQ(m.tet_property[0], 7);
    EXPECT_EQ(m.tet_origin[0].id, 10u);
    EXPECT_NEAR(mesh_volume(m), 1.0 / 6, kTol);
    EXPECT_NEAR(m.nodes[1][0], 1.0, kTol);
    EXPECT_NEAR(m.nodes[3][2], 1.0, kTol);
    EXPECT_EQ(m.inverted_tets, 0u);
  }
}

TEST(GeometryNastran, SkipsExecutiveAndCaseControlBeforeBeginBulk) {
  const std::string text = std::string(
                               "SOL 101\n"
                               "CEND\n"
                               "TITLE = a test, with commas\n"
                               "SUBCASE 1\n"
                               "BEGIN BULK\n") +
                           kFree + "GRID,99,,not read after ENDDATA\n";
  const Mesh m = parse_nastran(text, "deck.dat");
  EXPECT_EQ(m.nodes.size(), 4u);
  EXPECT_TRUE(m.warnings.empty());
}

TEST(GeometryNastran, TabsInSmallFieldAndLowerCaseNames) {
  const Mesh m = parse_nastran(
      "grid\t1\t\t0.0\t0.0\t0.0\n"
      "grid\t2\t\t1.0\t0.0\t0.0\n"
      "grid\t3\t\t0.0\t1.0\t0.0\n"
      "grid\t4\t\t0.0\t0.0\t1.0\n"
      "ctetra\t1\t1\t1\t2\t3\t4\n",
      "tabs.bdf");
  EXPECT_NEAR(mesh_volume(m), 1.0 / 6, kTol);
  ASSERT_EQ(m.warnings.size(), 1u);  // no ENDDATA
  EXPECT_NE(m.warnings[0].find("ENDDATA"), std::string::npos);
}

TEST(GeometryNastran, TenNodeTetKeepsItsCorners) {
  const std::string grids =
      "GRID,1,,0.0,0.0,0.0\nGRID,2,,1.0,0.0,0.0\nGRID,3,,0.0,1.0,0.0\nGRID,4,,0.0,0.0,1.0\n"
      "GRID,5,,0.5,0.0,0.0\nGRID,6,,0.5,0.5,0.0\nGRID,7,,0.0,0.5,0.0\nGRID,8,,0.0,0.0,0.5\n"
      "GRID,9,,0.5,0.0,0.5\nGRID,10,,0.0,0.5,0.5\n";
  const std::string small =
      "CTETRA  1       1       1       2       3       4       5       6       +E1\n"
      "+E1     7       8       9       10\n";
  const std::string free = "CTETRA,1,1,1,2,3,4,5,6,+E1\n+E1,7,8,9,10\n";
  const std::string blank_cont =
      "CTETRA  1       1       1       2       3       4       5       6\n"
      "        7       8       9       10\n";
  for (const auto& card : {small, free, blank_cont}) {
    const Mesh m = parse_nastran(grids + card, "tet10.bdf");
    ASSERT_EQ(m.tets.size(), 1u);
    EXPECT_EQ(m.node_id[m.tets[0][0]], 1u);
    EXPECT_EQ(m.node_id[m.tets[0][3]], 4u);
    EXPECT_NEAR(mesh_volume(m), 1.0 / 6, kTol);
  }
}

TEST(GeometryNastran, ShellCardsKeepTheirPropertyIds) {
  const Mesh m = parse_nastran(
      "GRID,1,,0.0,0.0,0.0\nGRID,2,,1.0,0.0,0.0\nGRID,3,,1.0,1.0,0.0\nGRID,4,,0.0,1.0,0.0\n"
      "CTRIA3,1,5,1,2,3\n"
      "CQUAD4,2,6,1,2,3,4\n"
      "CTRIA3,3,,1,3,4\n"
      "CHEXA,9,1,1,2,3,4,1,2,+\n+,3,4\n"
      "ENDDATA\n",
      "shells.bdf");
  ASSERT_EQ(m.tris.size(), 2u);
  ASSERT_EQ(m.quads.size(), 1u);
  EXPECT_EQ(m.tri_property[0], 5);
  EXPECT_EQ(m.tri_property[1], 3);  // blank PID defaults to the element id
  EXPECT_EQ(m.quad_property[0], 6);
  EXPECT_EQ(m.dim(), 2);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("CHEXA"), std::string::npos);
}

TEST(GeometryNastran, InvertedTetIsCountedAndReoriented) {
  const Mesh m = parse_nastran(
      "GRID,1,,0.0,0.0,0.0\nGRID,2,,1.0,0.0,0.0\nGRID,3,,0.0,1.0,0.0\nGRID,4,,0.0,0.0,1.0\n"
      "GRID,5,,0.0,0.0,-1.0\n"
      "CTETRA,1,1,1,2,3,4\nCTETRA,2,1,1,2,3,5\n",
      "inv.bdf");
  EXPECT_EQ(m.inverted_tets, 1u);
  for (const auto& t : m.tets)
    EXPECT_GT(tet_volume6(m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]], m.nodes[t[3]]), 0);
  EXPECT_NEAR(mesh_volume(m), 2.0 / 6, kTol);
}

TEST(GeometryNastran, GridsMayFollowTheElementsAndIncludesAreFollowed) {
  const auto dir = geomtest::scratch();
  geomtest::write_text(dir / "grids.bdf",
                       "GRID,1,,0.0,0.0,0.0\nGRID,2,,1.0,0.0,0.0\nGRID,3,,0.0,1.0,0.0\n");
  geomtest::write_text(dir / "main.bdf",
                       "BEGIN BULK\nCTETRA,1,1,1,2,3,4\nINCLUDE 'grids.bdf'\n"
                       "GRID,4,,0.0,0.0,1.0\nENDDATA\n");
  const Mesh m = read_nastran(dir / "main.bdf");
  EXPECT_NEAR(mesh_volume(m), 1.0 / 6, kTol);
  NastranOptions no_include;
  no_include.allow_include = false;
  EXPECT_THROW(read_nastran(dir / "main.bdf", no_include), armando::InputError);
}

// Cards whose line starts with `name` (free or small field), counted without the reader.
std::size_t count_cards(const fs::path& file, const std::string& name) {
  std::istringstream in(geomtest::read_text(file));
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);)
    if (line.rfind(name, 0) == 0 && line.size() > name.size() &&
        (line[name.size()] == ',' || line[name.size()] == ' '))
      ++n;
  return n;
}

// The meshes gmsh wrote at build time (tests/meshes.cmake): every card read, the exact cube
// volume, and the cylinder and disc below their shapes' volume (a polyhedron inscribed in a
// convex shape) by less than the coarse mesh's chord error.
TEST(GeometryNastran, ReadsWhatGmshWrites) {
  GEOMTEST_NEED_BUILT_MESH(cube, "unit_cube_free");
  const auto cylinder = geomtest::built_mesh("cylinder_d2_l8_free");
  const auto small = geomtest::built_mesh("cylinder_d2_l8_small");
  const auto disc = geomtest::built_mesh("disc_r1_free");
  const struct {
    fs::path file;
    int dim;
    double lo, hi;  // bounds on the volume (area for the disc)
  } meshes[] = {{cube, 3, 1 - 1e-9, 1 + 1e-9},
                {cylinder, 3, 0.95 * 8 * M_PI, 8 * M_PI},
                {small, 3, 0.95 * 8 * M_PI, 8 * M_PI},
                {disc, 2, 0.98 * M_PI, M_PI}};
  for (const auto& f : meshes) {
    const Mesh m = read_nastran(f.file);
    EXPECT_EQ(m.nodes.size(), count_cards(f.file, "GRID")) << f.file;
    EXPECT_EQ(m.tets.size(), count_cards(f.file, "CTETRA")) << f.file;
    EXPECT_EQ(m.tris.size(), count_cards(f.file, "CTRIA3")) << f.file;
    EXPECT_GT(f.dim == 3 ? m.tets.size() : m.tris.size(), 100u) << f.file;
    EXPECT_GE(mesh_volume(m), f.lo) << f.file;
    EXPECT_LE(mesh_volume(m), f.hi) << f.file;
    EXPECT_EQ(m.dim(), f.dim) << f.file;
    EXPECT_TRUE(m.warnings.empty()) << f.file;
  }
}

// Small field keeps ~6 significant digits of the same mesh.
TEST(GeometryNastran, SmallAndFreeFieldAgree) {
  GEOMTEST_NEED_BUILT_MESH(free_file, "cylinder_d2_l8_free");
  const Mesh a = read_nastran(free_file);
  const Mesh b = read_nastran(geomtest::built_mesh("cylinder_d2_l8_small"));
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i)
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(a.nodes[i][d], b.nodes[i][d], 1e-5);
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_NEAR(mesh_volume(a), mesh_volume(b), 1e-5 * mesh_volume(a));
}

TEST(GeometryNastran, GmshLargeFieldAndSecondOrderMatchFreeField) {
  GEOMTEST_NEED_GMSH();
  GEOMTEST_NEED_BUILT_MESH(free_file, "cylinder_d2_l8_free");
  const Mesh reference = read_nastran(free_file);
  const auto geo = geomtest::data_dir() / "cylinder_d2_l8.geo";
  const auto dir = geomtest::scratch();
  for (const auto& [name, args] :
       {std::pair{"large", "-setnumber Mesh.BdfFieldFormat 2"},
        std::pair{"order2", "-order 2 -setnumber Mesh.BdfFieldFormat 2"}}) {
    const auto out = dir / (std::string(name) + ".bdf");
    const std::string cmd = "gmsh '" + geo.string() + "' -3 -v 0 -format bdf " + args + " -o '" +
                            out.string() + "' > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const Mesh m = read_nastran(out);
    EXPECT_EQ(m.tets.size(), reference.tets.size()) << name;
    // The reader keeps a ten-node tetrahedron's corners: the same volume.
    EXPECT_NEAR(mesh_volume(m), mesh_volume(reference), 1e-5 * mesh_volume(reference)) << name;
  }
}

}  // namespace

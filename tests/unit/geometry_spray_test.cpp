// Spraying: particle count x dx^3 against the mesh volume, no particle outside the mesh
// (checked by an independent brute-force test and against the analytic shape), outward
// normals on the surfaces, lattice offsets and the shared-face tie rule.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "armando/error.hpp"
#include "armando/geometry/nastran_reader.hpp"
#include "armando/geometry/point_location.hpp"
#include "armando/geometry/read_mesh.hpp"
#include "armando/geometry/spray.hpp"
#include "geometry_test_support.hpp"

namespace {

using namespace armando::geometry;
using armando::Kind;
using armando::ParticleSet;

Vec3 position(const ParticleSet& ps, std::size_t i) { return {ps.x[0][i], ps.x[1][i], ps.x[2][i]}; }
Vec3 normal(const ParticleSet& ps, std::size_t i) {
  const auto& n = ps.field("normal").data;
  return {n[3 * i], n[3 * i + 1], n[3 * i + 2]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// A box [0,a]x[0,b]x[0,c] as 12 tetrahedra around its centre (two per face).
Mesh box_mesh(double a, double b, double c) {
  std::string t;
  int id = 1;
  for (int k = 0; k < 8; ++k)
    t += "GRID," + std::to_string(id++) + ",," + std::to_string(k & 1 ? a : 0) + "," +
         std::to_string(k & 2 ? b : 0) + "," + std::to_string(k & 4 ? c : 0) + "\n";
  t += "GRID,9,," + std::to_string(a / 2) + "," + std::to_string(b / 2) + "," +
       std::to_string(c / 2) + "\n";
  // Faces as corner quads (node numbers 1..8 = bit pattern + 1), each split in two.
  const int faces[6][4] = {{1, 3, 7, 5}, {2, 6, 8, 4}, {1, 5, 6, 2},
                           {3, 4, 8, 7}, {1, 2, 4, 3}, {5, 7, 8, 6}};
  int e = 1;
  for (const auto& f : faces) {
    t += "CTETRA," + std::to_string(e++) + ",1," + std::to_string(f[0]) + "," +
         std::to_string(f[1]) + "," + std::to_string(f[2]) + ",9\n";
    t += "CTETRA," + std::to_string(e++) + ",1," + std::to_string(f[0]) + "," +
         std::to_string(f[2]) + "," + std::to_string(f[3]) + ",9\n";
  }
  return parse_nastran(t + "ENDDATA\n", "box.bdf");
}

// Count x dx^dim within `tol` of the mesh volume; every particle (or one in `stride`)
// inside by the brute-force test; fluid particles first, each lattice point once.
void check_fill(const Mesh& mesh, const SprayResult& r, double tol, std::size_t stride) {
  const auto& st = r.stats;
  const double filled = static_cast<double>(st.particles) * std::pow(st.dx, st.dim);
  EXPECT_NEAR(filled / st.mesh_volume, 1.0, tol) << mesh.source;
  std::size_t outside = 0;
  for (std::size_t i = 0; i < st.particles; i += stride)
    if (!geomtest::inside_brute_force(mesh, position(r.particles, i))) ++outside;
  EXPECT_EQ(outside, 0u) << mesh.source;
  for (std::size_t i = 0; i < st.particles; ++i) ASSERT_EQ(r.particles.kind[i], Kind::fluid);
  for (std::size_t i = st.particles; i < r.particles.size(); ++i)
    ASSERT_EQ(r.particles.kind[i], Kind::wall);
}

SprayOptions options(double dx, bool surfaces = false) {
  SprayOptions o;
  o.dx = dx;
  o.surfaces.all = surfaces;
  return o;
}

// Lattice points inside the mesh by the brute-force test: strictly inside (`tol` < 0) or with
// the points on faces (`tol` > 0), so a point on the boundary counts either way.
std::size_t brute_force_count(const Mesh& mesh, double dx, double tol) {
  const Lattice lattice = make_lattice(bounding_box(mesh), dx, LatticeOffset::cell, 3);
  std::size_t n = 0;
  for (std::uint64_t i = 0; i < lattice.size(); ++i)
    if (geomtest::inside_brute_force(mesh, lattice.point(i), tol)) ++n;
  return n;
}

TEST(GeometrySpray, CylinderCountsMatchABruteForceCount) {
  GEOMTEST_NEED_BUILT_MESH(file, "cylinder_d2_l8_free");
  const Mesh m = read_mesh(file);
  for (const double dx : {0.2, 0.1}) {
    const auto r = spray(m, options(dx));
    EXPECT_GE(r.stats.particles, brute_force_count(m, dx, -1e-9)) << dx;
    EXPECT_LE(r.stats.particles, brute_force_count(m, dx, 1e-9)) << dx;
    EXPECT_NEAR(static_cast<double>(r.stats.particles) * dx * dx * dx / mesh_volume(m), 1.0, 0.02)
        << dx;
  }
  const auto r = spray(m, options(2.0 / 32));  // 32 particles across
  check_fill(m, r, 0.01, 7);
}

TEST(GeometrySpray, MassDensityAndSmoothingLength) {
  GEOMTEST_NEED_BUILT_MESH(cube, "unit_cube_free");
  const Mesh m = read_mesh(cube);
  SprayOptions o = options(0.1, true);
  o.rho0 = 13540;
  o.h_factor = 1.5;
  o.material = 3;
  const auto r = spray(m, o);
  const auto& ps = r.particles;
  ASSERT_EQ(r.stats.particles, 1000u);
  ASSERT_EQ(ps.size(), ps.n_real);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    EXPECT_DOUBLE_EQ(ps.m[i], 13540 * 1e-3);
    EXPECT_DOUBLE_EQ(ps.rho[i], 13540);
    EXPECT_DOUBLE_EQ(ps.h[i], 0.15);
    EXPECT_EQ(ps.material[i], 3);
    EXPECT_EQ(ps.id[i], i);
  }
  // Cell-centred: the first point sits half a spacing in from the corner.
  EXPECT_NEAR(ps.x[0][0], 0.05, 1e-12);
  EXPECT_NEAR(ps.x[1][0], 0.05, 1e-12);
  EXPECT_NEAR(ps.x[2][0], 0.05, 1e-12);
}

TEST(GeometrySpray, NodeLatticeOnABoxGivesEachPointOnce) {
  // Node-aligned points lie on the box faces and on the inner diagonal faces of the 12
  // tets; the tie rule gives each to one tet, and keeps the faces towards -x, -y, -z.
  const Mesh m = box_mesh(1.0, 2.0, 1.5);
  SprayOptions o = options(0.125);
  o.offset = LatticeOffset::node;
  const auto node = spray(m, o);
  EXPECT_EQ(node.stats.overlap_points, 0u);
  EXPECT_EQ(node.stats.particles, 8u * 16u * 12u);
  EXPECT_NEAR(node.particles.x[0][0], 0.0, 1e-15);
  const auto cell = spray(m, options(0.125));
  EXPECT_EQ(cell.stats.particles, 8u * 16u * 12u);
  check_fill(m, cell, 1e-12, 1);
}

TEST(GeometrySpray, InvertedTetsAreStillFilled) {
  Mesh m = box_mesh(1, 1, 1);
  const auto before = spray(m, options(0.1)).stats.particles;
  // Re-read the box with every other tet written inside out.
  std::string t;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    t += "GRID," + std::to_string(m.node_id[i]) + ",," + std::to_string(m.nodes[i][0]) + "," +
         std::to_string(m.nodes[i][1]) + "," + std::to_string(m.nodes[i][2]) + "\n";
  for (std::size_t e = 0; e < m.tets.size(); ++e) {
    auto n = m.tets[e];
    if (e % 2) std::swap(n[0], n[1]);
    t += "CTETRA," + std::to_string(e + 1) + ",1";
    for (auto k : n) (t += ",") += std::to_string(m.node_id[k]);
    t += "\n";
  }
  const Mesh inverted = parse_nastran(t, "inverted.bdf");
  EXPECT_EQ(inverted.inverted_tets, 6u);
  const auto r = spray(inverted, options(0.1));
  EXPECT_EQ(r.stats.particles, before);
  EXPECT_EQ(r.stats.inverted_tets, 6u);
}

TEST(GeometrySpray, GmshCubeCylinderAndSphereFillTheirVolume) {
  GEOMTEST_NEED_GMSH();
  struct Shape {
    const char* geo;
    double width;  // extent across: 40 particles across (at 32 the cylinder's lattice count
                   // is still 1.1 % above its volume, the Gauss-circle error of a 16 dx disc)
  };
  for (const Shape& s : {Shape{"cube", 1.0}, Shape{"cylinder", 2.0}, Shape{"sphere", 2.0}}) {
    for (const char* ext : {".msh", ".bdf"}) {
      const Mesh m = read_mesh(geomtest::gmsh_mesh(s.geo, ext));
      const double dx = s.width / 40;
      const auto r = spray(m, options(dx));
      SCOPED_TRACE(std::string(s.geo) + ext);
      check_fill(m, r, 0.01, 13);
      // Against the analytic shape, all particles (the mesh is inscribed in it).
      const double eps = 1e-9;
      for (std::size_t i = 0; i < r.stats.particles; ++i) {
        const Vec3 x = position(r.particles, i);
        if (std::string(s.geo) == "sphere") {
          ASSERT_LE(std::sqrt(dot(x, x)), 1 + eps);
        } else if (std::string(s.geo) == "cylinder") {
          ASSERT_LE(std::hypot(x[0], x[1]), 1 + eps);
          ASSERT_GE(x[2], -eps);
          ASSERT_LE(x[2], 4 + eps);
        } else {
          for (double c : x) {
            ASSERT_GE(c, -eps);
            ASSERT_LE(c, 1 + eps);
          }
        }
      }
    }
  }
}

TEST(GeometrySpray, SphereSurfaceNormalsPointOut) {
  GEOMTEST_NEED_GMSH();
  const Mesh m = read_mesh(geomtest::gmsh_mesh("sphere", ".msh"));
  const double dx = 2.0 / 40;
  const auto all = spray(m, options(dx, true));
  ASSERT_GT(all.stats.virtual_particles, 0u);
  // Each virtual particle stands for about dx^2 of surface.
  // (n^2 points per triangle, n rounded: loose when triangles are about dx across).
  EXPECT_NEAR(all.stats.virtual_particles * dx * dx / (4 * M_PI), 1.0, 0.15);
  auto check = [&](const SprayResult& r) {
    for (std::size_t i = r.stats.particles; i < r.particles.size(); ++i) {
      const Vec3 x = position(r.particles, i), n = normal(r.particles, i);
      ASSERT_NEAR(dot(n, n), 1.0, 1e-12);
      ASSERT_GT(dot(n, x), 0) << i;
      ASSERT_GT(dot(n, x) / std::sqrt(dot(x, x)), 0.9) << i;
      ASSERT_NEAR(std::sqrt(dot(x, x)), 1.0, 0.02);
    }
  };
  check(all);
  // The same surface chosen by its physical id (triangles in the file, wound by gmsh).
  SprayOptions by_id = options(dx);
  by_id.surfaces.ids = {2};
  const auto skin = spray(m, by_id);
  EXPECT_EQ(skin.stats.virtual_particles, all.stats.virtual_particles);
  check(skin);
  // Fluid particles carry a zero normal.
  EXPECT_EQ(normal(all.particles, 0), (Vec3{0, 0, 0}));
}

TEST(GeometrySpray, CylinderSurfaceNormalsPointOut) {
  GEOMTEST_NEED_GMSH();
  const Mesh m = read_mesh(geomtest::gmsh_mesh("cylinder", ".bdf"));
  const auto r = spray(m, options(2.0 / 32, true));
  ASSERT_GT(r.stats.virtual_particles, 0u);
  const double area = 2 * M_PI * 4 + 2 * M_PI;
  EXPECT_NEAR(r.stats.virtual_particles * std::pow(2.0 / 32, 2) / area, 1.0, 0.05);
  for (std::size_t i = r.stats.particles; i < r.particles.size(); ++i) {
    const Vec3 x = position(r.particles, i), n = normal(r.particles, i);
    ASSERT_GT(dot(n, Vec3{x[0], x[1], x[2] - 2}), 0) << i;  // from the centre
    const bool cap = x[2] < 1e-9 || x[2] > 4 - 1e-9;
    if (cap) {
      ASSERT_NEAR(std::abs(n[2]), 1.0, 1e-9);
    } else {
      ASSERT_GT(dot(n, Vec3{x[0], x[1], 0}), 0.9) << i;  // from the axis
    }
  }
}

TEST(GeometrySpray, SurfaceCardsAreOrientedOutward) {
  // A unit tet with its x = 0 face given as a CTRIA3 wound inward, and its z = 0 face as a
  // CTRIA3 on nodes of its own (no tet face): both must come out pointing outward.
  const std::string t =
      "GRID,1,,0.0,0.0,0.0\nGRID,2,,1.0,0.0,0.0\nGRID,3,,0.0,1.0,0.0\nGRID,4,,0.0,0.0,1.0\n"
      "GRID,11,,0.0,0.0,0.0\nGRID,12,,1.0,0.0,0.0\nGRID,13,,0.0,1.0,0.0\n"
      "CTETRA,1,1,1,2,3,4\n"
      "CTRIA3,2,5,1,4,3\n"
      "CTRIA3,3,6,11,13,12\n"
      "CTRIA3,4,6,11,12,13\n";
  const Mesh m = parse_nastran(t, "cards.bdf");
  for (int id : {5, 6}) {
    SprayOptions o = options(0.1);
    o.surfaces.ids = {id};
    const auto r = spray(m, o);
    ASSERT_GT(r.stats.virtual_particles, 0u);
    for (std::size_t i = r.stats.particles; i < r.particles.size(); ++i) {
      const Vec3 n = normal(r.particles, i);
      EXPECT_NEAR(id == 5 ? n[0] : n[2], -1.0, 1e-12);
    }
  }
  SprayOptions o = options(0.1);
  o.surfaces.ids = {42};
  EXPECT_THROW(spray(m, o), armando::InputError);
}

TEST(GeometrySpray, DiscGivesATwoDimensionalSet) {
  GEOMTEST_NEED_BUILT_MESH(disc, "disc_r1_free");
  const Mesh m = read_mesh(disc);
  const double dx = 2.0 / 40;
  const auto r = spray(m, options(dx, true));
  EXPECT_EQ(r.particles.dim, 2);
  EXPECT_EQ(r.stats.dim, 2);
  EXPECT_NEAR(r.stats.particles * dx * dx / r.stats.mesh_volume, 1.0, 0.01);
  EXPECT_DOUBLE_EQ(r.particles.m[0], 1000 * dx * dx);
  for (std::size_t i = 0; i < r.stats.particles; ++i) {
    const Vec3 x = position(r.particles, i);
    ASSERT_EQ(x[2], 0.0);
    ASSERT_LE(std::hypot(x[0], x[1]), 1 + 1e-9);
  }
  // Boundary edges: perimeter / dx points, normals radial and in the plane.
  EXPECT_NEAR(r.stats.virtual_particles * dx / (2 * M_PI), 1.0, 0.05);
  for (std::size_t i = r.stats.particles; i < r.particles.size(); ++i) {
    const Vec3 x = position(r.particles, i), n = normal(r.particles, i);
    ASSERT_EQ(n[2], 0.0);
    ASSERT_GT(dot(n, x), 0.9 * std::hypot(x[0], x[1]));
  }
}

TEST(GeometrySpray, LocatorAgreesWithTheLattice) {
  GEOMTEST_NEED_BUILT_MESH(small, "cylinder_d2_l8_small");
  const Mesh m = read_mesh(small);
  const TetLocator locator(m);
  const auto r = spray(m, options(0.1));
  for (std::size_t i = 0; i < r.stats.particles; i += 5)
    ASSERT_TRUE(locator.contains(position(r.particles, i))) << i;
  EXPECT_FALSE(locator.contains({0, 0, 8.5}));
  EXPECT_FALSE(locator.contains({1.01, 0, 4}));
}

TEST(GeometrySpray, RefusesBadOptions) {
  const Mesh m = box_mesh(1, 1, 1);
  EXPECT_THROW(spray(m, options(0)), armando::InputError);
  EXPECT_THROW(spray(m, options(-1)), armando::InputError);
  EXPECT_THROW(spray(m, options(1e-9)), armando::InputError);  // lattice far too large
  SprayOptions o = options(0.1);
  o.rho0 = 0;
  EXPECT_THROW(spray(m, o), armando::InputError);
}

}  // namespace

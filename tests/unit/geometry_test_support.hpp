// Helpers shared by the geometry tests: meshes made by gmsh at build or test time, a scratch
// folder, and a brute-force point-in-tetrahedron check that shares no code with the sprayer.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "armando/geometry/mesh.hpp"

namespace geomtest {

namespace fs = std::filesystem;
using armando::geometry::Mesh;
using armando::geometry::Vec3;

inline fs::path data_dir() { return fs::path(ARMANDO_SOURCE_DIR) / "tests/data/meshes"; }

// The Nastran meshes tests/meshes.cmake has gmsh write at build time (unit_cube_free,
// cylinder_d2_l8_free, cylinder_d2_l8_small, disc_r1_free); empty when gmsh was missing.
inline fs::path built_mesh(const std::string& name) {
  const fs::path p = fs::path(ARMANDO_TEST_MESHES) / (name + ".bdf");
  return fs::exists(p) ? p : fs::path();
}

#define GEOMTEST_NEED_BUILT_MESH(var, name)                                              \
  const auto var = geomtest::built_mesh(name);                                           \
  if (var.empty())                                                                       \
  GTEST_SKIP() << "no " << ARMANDO_TEST_MESHES << "/" << (name) << ".bdf: gmsh was not " \
               << "found when the tests were configured"

// A folder of this test process's own (ctest runs tests in parallel processes).
inline fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(ARMANDO_BINARY_DIR) / "test-output" / "geometry" /
                       (std::string(info ? info->name() : "x") + "-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

inline bool have_gmsh() { return std::system("gmsh --version > /dev/null 2>&1") == 0; }

#define GEOMTEST_NEED_GMSH() \
  if (!geomtest::have_gmsh()) GTEST_SKIP() << "gmsh is not on PATH"

// Meshes tests/data/meshes/<geo>.geo with gmsh into the scratch folder; `args` are extra gmsh
// options, `ext` picks the format (".msh": msh41, ".bdf": Nastran).
inline fs::path gmsh_mesh(const std::string& geo, const std::string& ext, int dim = 3,
                          const std::string& args = "") {
  const fs::path out = scratch() / (geo + ext);
  const std::string format = ext == ".msh" ? "msh41" : "bdf";
  const std::string cmd = "gmsh '" + (data_dir() / (geo + ".geo")).string() + "' -" +
                          std::to_string(dim) + " -v 0 -format " + format + " " + args + " -o '" +
                          out.string() + "' > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0 || !fs::exists(out)) ADD_FAILURE() << "gmsh failed: " << cmd;
  return out;
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// Barycentric test against every tetrahedron, with a tolerance relative to the tet size.
inline bool inside_brute_force(const Mesh& mesh, const Vec3& x, double tol = 1e-9) {
  for (const auto& t : mesh.tets) {
    const Vec3 &a = mesh.nodes[t[0]], &b = mesh.nodes[t[1]], &c = mesh.nodes[t[2]],
               &d = mesh.nodes[t[3]];
    auto det = [](const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
      const double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
      const double v[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
      const double w[3] = {s[0] - p[0], s[1] - p[1], s[2] - p[2]};
      return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
             u[2] * (v[0] * w[1] - v[1] * w[0]);
    };
    const double v = det(a, b, c, d);
    const double l0 = det(x, b, c, d) / v, l1 = det(a, x, c, d) / v, l2 = det(a, b, x, d) / v,
                 l3 = det(a, b, c, x) / v;
    if (l0 >= -tol && l1 >= -tol && l2 >= -tol && l3 >= -tol) return true;
  }
  return false;
}

}  // namespace geomtest

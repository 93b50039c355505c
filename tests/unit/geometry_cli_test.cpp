// armando spray: the JSON summary, the particle file it writes, and its exit codes.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>

#include "armando/io/particle_file.hpp"
#include "geometry_test_support.hpp"

namespace {

struct SprayRun {
  int code;
  std::string out, err;
};

// 'path', for the shell.
std::string quoted(const std::filesystem::path& p) {
  std::string s = "'";
  s += p.string();
  s += "'";
  return s;
}

SprayRun run_spray(const std::string& args) {
  const auto dir = geomtest::scratch();
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = std::string("'") + ARMANDO_APP + "' spray " + args + " > '" +
                          out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, geomtest::read_text(out),
          geomtest::read_text(err)};
}

TEST(GeometryCli, SpraysACubeAndWritesTheParticleFile) {
  const auto h5 = geomtest::scratch() / "cube.h5";
  GEOMTEST_NEED_BUILT_MESH(mesh, "unit_cube_free");
  const SprayRun fine =
      run_spray(quoted(mesh) + " --dx 0.01 --scale 0.1 --rho0 1354 " +
                "--material mercury --surfaces all -o '" + h5.string() + "' --json");
  ASSERT_EQ(fine.code, 0) << fine.err;
  const YAML::Node k = YAML::Load(fine.out);
  EXPECT_EQ(k["particles"].as<std::size_t>(), 1000u);
  EXPECT_NEAR(k["mesh_volume"].as<double>(), 1e-3, 1e-12);
  EXPECT_NEAR(k["dx"].as<double>(), 0.01, 1e-15);
  EXPECT_EQ(k["inverted_tets"].as<int>(), 0);
  EXPECT_EQ(k["bbox"].size(), 2u);
  EXPECT_NEAR(k["bbox"][1][2].as<double>(), 0.1, 1e-12);
  EXPECT_GE(k["seconds"].as<double>(), 0.0);
  const std::size_t virtuals = k["virtual_particles"].as<std::size_t>();
  // About one per dx^2 of the 0.06 m^2 skin (loose: its triangles are under 2 dx across).
  EXPECT_NEAR(virtuals * 1e-4 / 0.06, 1.0, 0.35);

  std::vector<std::string> names;
  const armando::ParticleSet ps = armando::read_particle_file(h5, &names);
  ASSERT_EQ(ps.size(), 1000u + virtuals);
  ASSERT_EQ(names, std::vector<std::string>{"mercury"});
  EXPECT_NEAR(ps.m[0], 1354 * 1e-6, 1e-15);
  EXPECT_EQ(ps.kind[0], armando::Kind::fluid);
  EXPECT_EQ(ps.kind[1000], armando::Kind::wall);
  ASSERT_TRUE(ps.has_field("normal"));
  const auto& n = ps.field("normal").data;
  EXPECT_NEAR(n[3 * 1000] * n[3 * 1000] + n[3 * 1000 + 1] * n[3 * 1000 + 1] +
                  n[3 * 1000 + 2] * n[3 * 1000 + 2],
              1.0, 1e-12);
}

TEST(GeometryCli, BadInputExitsWithCode2AndNamesTheLine) {
  const auto bad = geomtest::data_dir() / "bad/missing_grid.bdf";
  const SprayRun r =
      run_spray(quoted(bad) + " --dx 0.1 -o '" + (geomtest::scratch() / "x.h5").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("missing_grid.bdf:7: CTETRA 2 names GRID 99"), std::string::npos) << r.err;
  EXPECT_EQ(run_spray("--dx 0.1 -o x.h5").code, 2);
  GEOMTEST_NEED_BUILT_MESH(cube, "unit_cube_free");
  const SprayRun typo = run_spray(quoted(cube) + " --dz 0.1 -o x.h5");
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.err.find("did you mean '--dx'"), std::string::npos) << typo.err;
  EXPECT_EQ(run_spray(quoted(cube) + " --dx 0.1 --offset middle -o x.h5").code, 2);
  EXPECT_EQ(run_spray(quoted(cube) + " --dx 0.1 --surfaces 1,x -o x.h5").code, 2);
}

TEST(GeometryCli, HumanSummaryWithoutJson) {
  GEOMTEST_NEED_BUILT_MESH(disc, "disc_r1_free");
  const SprayRun r = run_spray(quoted(disc) + " --dx 0.05 --offset node -o '" +
                               (geomtest::scratch() / "disc.h5").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2D"), std::string::npos) << r.out;
}

}  // namespace

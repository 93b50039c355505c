// Walls given as points with normals (shape: points, the legacy virtual particles that
// import-legacy writes to walls.h5): a flat floor of points makes the same ghosts as the
// plane it samples, and the run that follows is the same bit for bit; a particle on either
// side of the (two-sided) point wall is mirrored; bad point files are input errors.
#include <gtest/gtest.h>
#include <omp.h>

#include <filesystem>
#include <string>

#include "armando/case.hpp"
#include "armando/error.hpp"
#include "armando/io/particle_file.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/simulation.hpp"

namespace {

namespace fs = std::filesystem;

fs::path dir() {
  static const fs::path d = [] {
    const fs::path p =
        fs::temp_directory_path() / ("armando_wall_points_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

// Points on y = 0 every 2.5 mm over x in [-0.05, 0.15], normal +y (or -y: two-sided).
void write_floor(const fs::path& file, double ny, bool with_normal = true) {
  armando::ParticleSet ps;
  ps.dim = 2;
  for (int k = 0; k <= 80; ++k) {
    const std::size_t i = ps.add_real();
    ps.x[0][i] = -0.05 + 0.0025 * k;
    ps.m[i] = 0.0;
    ps.rho[i] = 1000.0;
    ps.h[i] = 0.013;
    ps.kind[i] = armando::Kind::wall;
  }
  if (with_normal) {
    auto& n = ps.add_field("normal", 3);
    for (std::size_t i = 0; i < ps.size(); ++i) n.data[3 * i + 1] = ny;
  }
  armando::write_particle_file(file, ps, {"water"});
}

std::string case_text(const std::string& wall) {
  return R"(name: points
dimension: 2
kernel: cubic_spline
density: continuity
integrator: leapfrog
time: {dt: 1.0e-4, steps: 20}
materials:
  water: {eos: polynomial, rho0: 1000.0, a1: 4.0e5}
particles:
  - {shape: box, min: [0, 0], max: [0.1, 0.1], dx: 0.01, h_factor: 1.3, material: water}
terms:
  - {type: pressure}
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.0}
  - {type: gravity}
boundaries:
  - {type: ghost, gravity: [0, -9.81, 0], )" +
         wall + R"(}
output: {checkpoint: false, writers: []}
)";
}

struct CaseRun {
  armando::Case c;
  armando::Simulation sim;
  CaseRun(const std::string& wall, const std::string& name)
      : c(armando::load_case_text(case_text(wall), dir(), {}, armando::global_registry())),
        sim(c, armando::global_registry(), options(name)) {}
  static armando::RunOptions options(const std::string& name) {
    omp_set_num_threads(1);
    armando::RunOptions o;
    o.output_dir = dir() / name;
    o.quiet = true;
    return o;
  }
};

TEST(WallPoints, FlatFloorOfPointsIsThePlane) {
  write_floor(dir() / "floor_up.h5", 1.0);
  write_floor(dir() / "floor_down.h5", -1.0);
  CaseRun plane("shape: plane, point: [0, 0], normal: [0, 1]", "plane");
  CaseRun up("shape: points, points: floor_up.h5", "up");
  CaseRun down("shape: points, points: floor_down.h5", "down");
  plane.sim.evaluate(0.0, 0.0);
  up.sim.evaluate(0.0, 0.0);
  down.sim.evaluate(0.0, 0.0);
  const auto& a = plane.sim.particles();
  ASSERT_EQ(a.ghosts(), 30u) << "three layers of 10 under the floor";
  for (CaseRun* r : {&up, &down}) {
    const auto& b = r->sim.particles();
    ASSERT_EQ(b.ghosts(), a.ghosts());
    for (std::size_t g = a.n_real; g < a.size(); ++g)
      for (int d = 0; d < 3; ++d) {
        EXPECT_EQ(a.x[d][g], b.x[d][g]);
        EXPECT_EQ(a.v[d][g], b.v[d][g]);
      }
  }
  for (int s = 0; s < 20; ++s) {
    plane.sim.advance();
    up.sim.advance();
  }
  const auto& pa = plane.sim.particles();
  const auto& pb = up.sim.particles();
  double fell = 0;
  for (std::size_t i = 0; i < pa.n_real; ++i) {
    EXPECT_EQ(pa.x[1][i], pb.x[1][i]);
    EXPECT_EQ(pa.rho[i], pb.rho[i]);
    fell = std::max(fell, std::abs(pa.v[1][i]));
    EXPECT_GT(pb.x[1][i], 0.0) << "particle " << i << " crossed the floor";
  }
  EXPECT_GT(fell, 0.0) << "gravity acted";
}

TEST(WallPoints, FileWithoutNormalsIsAnInputError) {
  write_floor(dir() / "no_normals.h5", 1.0, false);
  try {
    CaseRun r("shape: points, points: no_normals.h5", "bad");
    FAIL() << "accepted a point file without normals";
  } catch (const armando::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no 3-component field 'normal'"), std::string::npos)
        << e.what();
  }
}

}  // namespace

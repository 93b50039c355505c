// boundary/repulsive (Monaghan 1994, Liu & Liu 2003 eq. 4.93): one particle thrown at a
// wall at v0 = 1 m/s turns where the force's potential has taken its kinetic energy,
//   v0^2/2 = sum over wall points of D (s^12/12 - s^4/4 + 1/6),  s = r0/r, r < r0
// (the potential of n1 = 12, n2 = 4, zero at r0), and leaves with its speed (the force is
// conservative) -- against a plane surface and against a row of wall particles. A case without
// terms: only the wall force acts.
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

#include "armando/case.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/simulation.hpp"

namespace {

namespace fs = std::filesystem;

const char* kBounce = R"(
name: repulsive_bounce
dimension: 2
kernel: cubic_spline
density: continuity
integrator: leapfrog
time: {dt: 1.0e-6, steps: 7000}
materials:
  water: {eos: polynomial, rho0: 1000.0, a1: 4.0e5}
particles:
  - {shape: box, min: [0, 0.004], max: [0.001, 0.005], dx: 0.001, h_factor: 1.3,
     material: water, v: [0, -1]}
WALLS
terms: []
boundaries:
  - {type: repulsive, D: 1.0, r0: 0.002, BOUNDARY}
output: {checkpoint: false, writers: []}
)";

// Potential energy per unit mass above the zero of r >= r0, n1 = 12, n2 = 4, D = 1.
double potential(double r) {
  const double r0 = 0.002;
  if (r >= r0) return 0.0;
  const double s = r0 / r;
  return std::pow(s, 12) / 12 - std::pow(s, 4) / 4 + 1.0 / 6.0;
}

// Height where the potential of the wall points reaches v0^2/2 = 0.5 (bisection).
double turning_height(const std::function<double(double)>& u) {
  double lo = 1e-4, hi = 0.002;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (u(mid) > 0.5 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void bounce(const std::string& walls, const std::string& boundary, double expected_min) {
  omp_set_num_threads(1);
  std::string text = kBounce;
  text.replace(text.find("WALLS"), 5, walls);
  text.replace(text.find("BOUNDARY"), 8, boundary);
  armando::Registry& reg = armando::global_registry();
  const armando::Case c = armando::load_case_text(text, fs::temp_directory_path(), {}, reg);
  armando::RunOptions opt;
  opt.output_dir =
      fs::temp_directory_path() / ("armando_repulsive_bounce_" + std::to_string(::getpid()));
  fs::remove_all(opt.output_dir);
  opt.quiet = true;
  armando::Simulation sim(c, reg, opt);
  const auto& ps = sim.particles();
  // The one fluid particle (particles are reordered now and then: find it each step).
  auto fluid = [&] {
    std::size_t i = 0;
    while (ps.kind[i] != armando::Kind::fluid) ++i;
    return i;
  };
  double y_min = 1.0;
  while (sim.step() < 7000) {
    sim.advance();
    y_min = std::min(y_min, ps.x[1][fluid()]);
  }
  const std::size_t i = fluid();
  std::printf("turned at y = %.6f m (potential: %.6f m), leaves at vy = %.5f m/s\n", y_min,
              expected_min, ps.v[1][i]);
  EXPECT_NEAR(y_min, expected_min, 0.002 * expected_min);
  EXPECT_NEAR(ps.v[1][i], 1.0, 0.002) << "the bounce is elastic";
  EXPECT_NEAR(ps.v[0][i], 0.0, 1e-9) << "above a wall point: no sideways push";
  fs::remove_all(opt.output_dir);
}

TEST(RepulsiveWall, BouncesOffASurfaceWhereThePotentialSays) {
  bounce("", "shape: plane, point: [0, 0], normal: [0, 1]", turning_height(potential));
}

TEST(RepulsiveWall, BouncesOffWallParticles) {
  // Wall particles every 1 mm along y = 0, one right below the fluid particle (x = 0.5 mm).
  const std::string row =
      "  - {shape: box, min: [-0.01, -0.0005], max: [0.011, 0.0005], dx: 0.001, h_factor: 1.3, "
      "material: water, kind: wall}";
  auto u = [](double y) {
    double sum = 0;
    for (int k = -3; k <= 3; ++k) sum += potential(std::hypot(k * 0.001, y));
    return sum;
  };
  bounce(row, "shape: particles", turning_height(u));
}

TEST(RepulsiveWall, ExponentsMustBeOrdered) {
  std::string text = kBounce;
  text.replace(text.find("WALLS"), 5, "");
  text.replace(text.find("BOUNDARY"), 8, "n1: 4, n2: 12");
  armando::Registry& reg = armando::global_registry();
  const armando::Case c = armando::load_case_text(text, fs::temp_directory_path(), {}, reg);
  armando::RunOptions opt;
  opt.output_dir =
      fs::temp_directory_path() / ("armando_repulsive_bad_" + std::to_string(::getpid()));
  opt.quiet = true;
  EXPECT_THROW(armando::Simulation(c, reg, opt), armando::InputError);
}

}  // namespace

// boundary/ghost regularise: mass. A square lattice cut to a disc (a 2D pipe) with a ghost
// cylinder wall: the images of a lattice across a curved wall do not continue it, and the
// summation density next to the wall is off by per cents. After the mass iteration the
// summation density the run computes is uniform within 0.5 % everywhere in the disc.
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "armando/case.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/simulation.hpp"

namespace {

namespace fs = std::filesystem;

const char* kPipe = R"(
name: ghost_pipe
dimension: 2
kernel: cubic_spline
density: summation
time: {dt: 1.0e-5, steps: 1}
materials:
  water: {eos: polynomial, rho0: 1000.0, a1: 4.0e5}
particles:
  - {shape: sphere, centre: [0, 0], radius: 0.05, dx: 0.0025, h_factor: 1.3, material: water}
terms:
  - {type: pressure}
boundaries:
  - {type: ghost, shape: cylinder, centre: [0, 0], radius: 0.05, REGULARISE}
output: {checkpoint: false, writers: []}
)";

// Largest |rho/rho0 - 1| of the summation density over the disc, and the largest mass ratio.
std::pair<double, double> density_spread(const std::string& regularise) {
  omp_set_num_threads(1);
  std::string text = kPipe;
  text.replace(text.find("REGULARISE"), 10, regularise);
  armando::Registry& reg = armando::global_registry();
  const armando::Case c = armando::load_case_text(text, fs::temp_directory_path(), {}, reg);
  armando::RunOptions opt;
  opt.output_dir = fs::temp_directory_path() / ("armando_ghost_pipe_" + std::to_string(::getpid()));
  fs::remove_all(opt.output_dir);
  opt.quiet = true;
  armando::Simulation sim(c, reg, opt);
  sim.evaluate(0.0, 0.0);
  const auto& ps = sim.particles();
  double spread = 0, m_lo = 1e300, m_hi = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    spread = std::max(spread, std::abs(ps.rho[i] / 1000.0 - 1.0));
    m_lo = std::min(m_lo, ps.m[i]);
    m_hi = std::max(m_hi, ps.m[i]);
  }
  fs::remove_all(opt.output_dir);
  return {spread, m_hi / m_lo};
}

TEST(GhostRegularise, SummationDensityUniformNextToACylinder) {
  const auto before = density_spread("regularise: none");
  const auto after = density_spread("regularise: mass, tolerance: 1.0e-3");
  std::printf(
      "summation density spread in the pipe: %.2f %% -> %.3f %% (masses vary by a "
      "factor %.3f)\n",
      100 * before.first, 100 * after.first, after.second);
  EXPECT_GT(before.first, 0.01) << "the test needs a wall that disturbs the density";
  EXPECT_LT(after.first, 0.005);
}

}  // namespace

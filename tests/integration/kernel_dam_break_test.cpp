// Every kernel the library registers runs a small 2D dam break (water column 0.1 x 0.2 m,
// dx = 5 mm, against one-layer fixed walls) to t = 0.1 s: the run completes, no fluid
// leaves through the floor or the back wall, mass is unchanged, and the surge front lies in
// the measured range. Martin & Moyce (1952, square column a = 0.1 m, n^2 = 2): at
// T = t sqrt(2 g / a) = 1.40 the front is at Z = x/a ~ 1.9 from the back wall; Ritter's
// inviscid shallow-water front, a + 2 sqrt(g H) t = 0.38 m, is an upper bound.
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

std::string dam_break(const std::string& kernel) {
  return R"(
name: dam
dimension: 2
kernel: )" +
         kernel + R"(
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time: {dt: 0, courant: 0.2, end_time: 0.1}
materials:
  water: {eos: polynomial, rho0: 1000.0, a1: 4.0e5}
particles:
  - {shape: box, min: [0.005, 0.005], max: [0.1025, 0.2025], dx: 0.005, offset: node, h_factor: 1.3}
  - {shape: box, min: [-0.01, -0.01], max: [0.4025, 0.0025], dx: 0.005, offset: node, h_factor: 1.3, kind: wall, exclusive: true}
  - {shape: box, min: [-0.01, 0.005], max: [0.0025, 0.3025], dx: 0.005, offset: node, h_factor: 1.3, kind: wall, exclusive: true}
terms:
  - {type: pressure}
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.0}
  - {type: gravity}
boundaries:
  - {type: fixed_particles}
output: {checkpoint: false, writers: []}
)";
}

TEST(KernelDamBreak, EveryKernelRunsTheDamBreak) {
  omp_set_num_threads(1);
  armando::Registry& reg = armando::global_registry();
  const auto names = reg.names("kernel");
  ASSERT_GE(names.size(), 5u);
  // One folder per process: test runs of other build trees share the temporary directory.
  const fs::path root =
      fs::temp_directory_path() / ("armando_kernel_dam_break_" + std::to_string(::getpid()));
  for (const std::string& k : names) {
    const armando::Case c =
        armando::load_case_text(dam_break(k), fs::temp_directory_path(), {}, reg);
    armando::RunOptions opt;
    opt.output_dir = root / k;
    opt.quiet = true;
    armando::Simulation sim(c, reg, opt);
    const auto& ps = sim.particles();
    const double mass0 = sim.totals().mass;
    double lowest = 1.0, back = 1.0;
    while (sim.time() < 0.1 - 1e-12) {
      sim.advance();
      for (std::size_t i = 0; i < ps.n_real; ++i)
        if (ps.kind[i] == armando::Kind::fluid) {
          lowest = std::min(lowest, ps.x[1][i]);
          back = std::min(back, ps.x[0][i]);
        }
    }
    double front = 0.0;
    for (std::size_t i = 0; i < ps.n_real; ++i)
      if (ps.kind[i] == armando::Kind::fluid) front = std::max(front, ps.x[0][i]);
    std::printf("%-13s t = %.3f s, %ld steps: front %.3f m (Z = %.2f), lowest fluid y %.4f m\n",
                k.c_str(), sim.time(), sim.step(), front, front / 0.1, lowest);
    EXPECT_EQ(sim.totals().mass, mass0) << k;
    EXPECT_GT(lowest, 0.0025) << k << ": fluid reached the floor's particles";
    EXPECT_GT(back, 0.0025) << k << ": fluid reached the back wall's particles";
    EXPECT_GT(front, 0.15) << k;
    EXPECT_LT(front, 0.25) << k;
    fs::remove_all(opt.output_dir);
  }
  fs::remove_all(root);
}

}  // namespace

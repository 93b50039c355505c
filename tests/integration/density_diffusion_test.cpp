// Density diffusion in the continuity equation (density: {type: continuity, diffusion: ...}):
// a 2D water tank at rest, walls of fixed particles, under gravity. Started at uniform
// density, the column settles; with Fourtakas diffusion its pressure field must match the
// hydrostatic rho g (H - y) to within 1 % of rho g H (rms over the fluid, at t = 1.5 s),
// measurably better than without. Mass is conserved exactly (the volume
// integral of the diffusion vanishes: tests/unit/density_test.cpp).
#include <gtest/gtest.h>
#include <omp.h>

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

// Water 0.2 m wide, 0.2 m deep (dx = 0.01 m, 20 x 20 nodes at x, y = 0.01 .. 0.20; the surface
// half a spacing above the top layer: H = 0.205 m), three layers of wall below and beside.
// Tait EOS, c0 = 20 m/s (ten times sqrt(g H)).
std::string tank(const std::string& density) {
  return R"(
name: tank
dimension: 2
kernel: wendland_c2
nnps: linked_list
density: )" +
         density + R"(
smoothing: constant
integrator: leapfrog
time: {dt: 0, courant: 0.2, end_time: 1.5}
materials:
  water: {eos: tait, rho0: 1000.0, c0: 20}
particles:
  - {shape: box, min: [0.01, 0.01], max: [0.205, 0.205], dx: 0.01, offset: node, h_factor: 1.3, material: water}
  - {shape: box, min: [-0.02, -0.02], max: [0.235, 0.005], dx: 0.01, offset: node, h_factor: 1.3, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [-0.02, 0.01], max: [0.005, 0.305], dx: 0.01, offset: node, h_factor: 1.3, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.21, 0.01], max: [0.235, 0.305], dx: 0.01, offset: node, h_factor: 1.3, material: water, kind: wall, exclusive: true}
terms:
  - {type: pressure}
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.0}
  - {type: gravity}
boundaries:
  - {type: fixed_particles}
output: {checkpoint: false, writers: []}
)";
}

struct TankResult {
  double rms_err = 0.0;  // rms over the fluid of |p - rho g (H - y)| / (rho g H) at the end
  double max_err = 0.0;  // largest single-particle error at the end
  double mass0 = 0.0, mass1 = 0.0;
};

TankResult run_tank(const std::string& density) {
  omp_set_num_threads(1);
  armando::Registry& reg = armando::global_registry();
  const armando::Case c =
      armando::load_case_text(tank(density), fs::temp_directory_path(), {}, reg);
  armando::RunOptions opt;
  opt.output_dir =
      fs::temp_directory_path() / ("armando_density_diffusion_" + std::to_string(::getpid()));
  opt.quiet = true;
  armando::Simulation sim(c, reg, opt);
  const auto& ps = sim.particles();
  const double rho0 = 1000.0, g = 9.81, H = 0.205, scale = rho0 * g * H;
  auto error = [&](std::size_t i) {
    return std::abs(ps.p[i] - rho0 * g * (H - ps.x[1][i])) / scale;
  };
  TankResult r;
  r.mass0 = sim.totals().mass;
  while (sim.time() < 1.5 - 1e-9) sim.advance();
  double sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i)
    if (ps.kind[i] == armando::Kind::fluid) {
      sum2 += error(i) * error(i), ++n;
      r.max_err = std::max(r.max_err, error(i));
    }
  r.rms_err = std::sqrt(sum2 / n);
  r.mass1 = sim.totals().mass;
  fs::remove_all(opt.output_dir);
  return r;
}

// Measured (Wendland C2, dx = 1 cm, 400 fluid particles, t = 1.5 s): rms error 5.4 %
// without diffusion, 2.1 % Molteni, 0.65 % Fourtakas. The largest single-particle error with
// Fourtakas (2 %) is in the layer above the floor, where the fixed wall particles (DBC) leave
// a bump; in between, single particles at the wall corners spike for a few steps, which is
// why the field is judged at the end rather than at its worst moment.
TEST(DensityDiffusion, HydrostaticTankKeepsItsPressure) {
  const TankResult none = run_tank("continuity");
  const TankResult molteni = run_tank("{type: continuity, diffusion: molteni, delta: 0.1}");
  const TankResult fourtakas = run_tank("{type: continuity, diffusion: fourtakas, delta: 0.1}");
  for (auto [name, r] : {std::pair{"none", none}, {"molteni", molteni}, {"fourtakas", fourtakas}})
    std::printf(
        "%-9s |p - rho g (H - y)| / rho g H: rms over the fluid %.4f, "
        "largest particle %.4f (t = 1.5 s)\n",
        name, r.rms_err, r.max_err);
  EXPECT_LT(fourtakas.rms_err, 0.01);
  EXPECT_LT(fourtakas.rms_err, 0.5 * none.rms_err);
  EXPECT_LT(molteni.rms_err, 0.7 * none.rms_err);
  EXPECT_LT(fourtakas.max_err, 0.03);
  for (const TankResult& r : {none, molteni, fourtakas}) EXPECT_EQ(r.mass1, r.mass0);
}

}  // namespace

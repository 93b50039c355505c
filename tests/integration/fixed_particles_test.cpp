// boundary/fixed_particles (DualSPHysics dynamic boundary condition): a 2D water column at
// rest in a tank of fixed wall particles, under gravity, must stay put -- the pressure of
// the bottom fluid layer settles to the hydrostatic rho g (H - y) and no fluid particle
// crosses the floor -- and the walls' density never falls below its rest value.
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "armando/case.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/simulation.hpp"

namespace {

namespace fs = std::filesystem;

// Water 0.1 m wide, 20 layers (dx = 0.01 m) deep, on lattice nodes x = 0.01 .. 0.10,
// y = 0.01 .. 0.20; the surface is half a spacing above the top layer, H = 0.205 m. Walls:
// three layers below y = 0 and beside x = 0 and x = 0.11, made of a second material that the
// plugin turns into walls (the `materials` key). c0 = 20 m/s is ten times the fastest
// gravity-wave speed sqrt(g H) = 1.4 m/s (weakly compressible: density varies by ~1 %).
const char* kCase = R"(
name: column
dimension: 2
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time: {dt: 0, courant: 0.2, end_time: 1.0}
materials:
  water: {eos: polynomial, rho0: 1000.0, a1: 4.0e5}
  wall:  {eos: polynomial, rho0: 1000.0, a1: 4.0e5}
particles:
  - {shape: box, min: [0.01, 0.01], max: [0.105, 0.205], dx: 0.01, offset: node, h_factor: 1.3, material: water}
  - {shape: box, min: [-0.02, -0.02], max: [0.135, 0.005], dx: 0.01, offset: node, h_factor: 1.3, material: wall}
  - {shape: box, min: [-0.02, 0.01], max: [0.005, 0.305], dx: 0.01, offset: node, h_factor: 1.3, material: wall}
  - {shape: box, min: [0.11, 0.01], max: [0.135, 0.305], dx: 0.01, offset: node, h_factor: 1.3, material: wall}
terms:
  - {type: pressure}
  - {type: artificial_viscosity, alpha: 0.5, beta: 0.0}
  - {type: gravity}
boundaries:
  - {type: fixed_particles, materials: [wall]}
output: {checkpoint: false, writers: []}
)";

TEST(FixedParticles, WaterColumnStaysHydrostatic) {
  // 428 particles: one thread is faster than two, and threads are tested elsewhere.
  omp_set_num_threads(1);
  armando::Registry& reg = armando::global_registry();
  const armando::Case c = armando::load_case_text(kCase, fs::temp_directory_path(), {}, reg);
  armando::RunOptions opt;
  opt.output_dir =
      fs::temp_directory_path() / ("armando_fixed_particles_column_" + std::to_string(::getpid()));
  opt.quiet = true;
  armando::Simulation sim(c, reg, opt);
  const auto& ps = sim.particles();

  std::size_t walls = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i)
    walls += ps.kind[i] == armando::Kind::wall && ps.material[i] == 1;
  ASSERT_EQ(walls, 16u * 3u + 2u * 30u * 3u) << "the wall material's particles are walls";

  const double rho0 = 1000.0, g = 9.81, H = 0.205, dx = 0.01;
  double min_fluid_y = 1.0, min_wall_rho = 1e300, max_wall_drift = 0.0;
  const double wall_x0 = ps.x[0][ps.n_real - 1];  // a wall particle (the last region)
  const std::uint64_t wall_id = ps.id[ps.n_real - 1];
  while (sim.time() < 1.0 - 1e-9) {
    sim.advance();
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      if (ps.kind[i] == armando::Kind::fluid) {
        min_fluid_y = std::min(min_fluid_y, ps.x[1][i]);
      } else {
        min_wall_rho = std::min(min_wall_rho, ps.rho[i]);
        if (ps.id[i] == wall_id)
          max_wall_drift = std::max(max_wall_drift, std::abs(ps.x[0][i] - wall_x0));
      }
    }
  }
  // No fluid particle reaches the wall's top layer (y = 0), let alone passes it.
  EXPECT_GT(min_fluid_y, 0.5 * dx);
  EXPECT_EQ(max_wall_drift, 0.0) << "walls keep their place";
  // The floor keeps walls at or above rest density before every evaluation; the stored
  // half-step value may dip by one step's change, well under 0.01 %.
  EXPECT_GT(min_wall_rho, rho0 * (1 - 1e-4));

  // Bottom fluid layer (nodes at y = dx): mean pressure vs rho g (H - y) = 1913 Pa.
  double p_sum = 0, y_sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i)
    if (ps.kind[i] == armando::Kind::fluid && ps.x[1][i] < 1.5 * dx) {
      p_sum += ps.p[i];
      y_sum += ps.x[1][i];
      ++n;
    }
  ASSERT_GT(n, 5);
  const double p_bottom = p_sum / n, y_bottom = y_sum / n;
  const double p_hydro = rho0 * g * (H - y_bottom);
  std::printf(
      "bottom layer y = %.4f m: p = %.1f Pa, rho g (H - y) = %.1f Pa (%+.1f %%); "
      "lowest fluid y = %.4f m; lowest wall rho = %.3f kg/m^3\n",
      y_bottom, p_bottom, p_hydro, 100 * (p_bottom / p_hydro - 1), min_fluid_y, min_wall_rho);
  EXPECT_NEAR(p_bottom, p_hydro, 0.05 * p_hydro)
      << "bottom layer at y = " << y_bottom << " m: p = " << p_bottom
      << " Pa, rho g (H - y) = " << p_hydro << " Pa";
  fs::remove_all(opt.output_dir);
}

TEST(FixedParticles, UnknownMaterialIsAnInputError) {
  armando::Registry& reg = armando::global_registry();
  std::string text = kCase;
  text.replace(text.find("materials: [wall]"), 17, "materials: [steel]");
  EXPECT_THROW(
      {
        const armando::Case c = armando::load_case_text(text, fs::temp_directory_path(), {}, reg);
        armando::RunOptions opt;
        opt.output_dir = fs::temp_directory_path() /
                         ("armando_fixed_particles_bad_" + std::to_string(::getpid()));
        opt.quiet = true;
        armando::Simulation sim(c, reg, opt);
      },
      armando::InputError);
}

}  // namespace

namespace {

// A moving lid of fixed particles: the lid material's particles follow the sinusoidal
// motion x0 + A (sin(2 pi f t + phi) - sin phi) with its velocity, the tank stays put.
TEST(FixedParticles, LidFollowsItsMotion) {
  armando::Registry& reg = armando::global_registry();
  std::string text = kCase;
  text.replace(text.find("  - {type: fixed_particles, materials: [wall]}"), 46,
               "  - {type: fixed_particles, materials: [wall]}\n"
               "  - {type: fixed_particles, materials: [lid], motion: sinusoidal,\n"
               "     amplitude: [0.01, 0], frequency: 5, phase: 0.5}");
  text.replace(text.find("  wall:  {"), 10,
               "  lid:   {eos: polynomial, rho0: 1000.0, a1: 4.0e5}\n  wall:  {");
  text.replace(text.find("end_time: 1.0"), 13, "end_time: 0.02");
  text +=
      "  - {shape: box, min: [0.0, 0.3], max: [0.11, 0.32], dx: 0.01, offset: node, "
      "h_factor: 1.3, material: lid}\n";
  // The extra region goes under particles: move it there.
  const auto region = text.substr(text.rfind("  - {shape: box, min: [0.0, 0.3]"));
  text.erase(text.rfind("  - {shape: box, min: [0.0, 0.3]"));
  text.insert(text.find("terms:"), region);
  const armando::Case c = armando::load_case_text(text, fs::temp_directory_path(), {}, reg);
  armando::RunOptions opt;
  opt.output_dir =
      fs::temp_directory_path() / ("armando_fixed_particles_lid_" + std::to_string(::getpid()));
  fs::remove_all(opt.output_dir);
  opt.quiet = true;
  armando::Simulation sim(c, reg, opt);
  const auto& ps = sim.particles();
  std::map<std::uint64_t, double> x0;  // by id: particles are reordered now and then
  for (std::size_t i = 0; i < ps.n_real; ++i) x0[ps.id[i]] = ps.x[0][i];
  for (int k = 0; k < 20; ++k) sim.advance();
  const double t = sim.time() - sim.dt();  // the last evaluation's time (leap-frog: t_n)
  const double w = 2 * 3.14159265358979323846 * 5;
  std::size_t lid = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    if (ps.material[i] == 1) {  // materials: water, lid, wall
      ++lid;
      EXPECT_NEAR(ps.x[0][i] - x0[ps.id[i]], 0.01 * (std::sin(w * t + 0.5) - std::sin(0.5)), 1e-12);
      EXPECT_NEAR(ps.v[0][i], 0.01 * w * std::cos(w * t + 0.5), 1e-12);
    } else if (ps.material[i] == 2) {
      EXPECT_EQ(ps.x[0][i], x0[ps.id[i]]) << "the tank does not move";
    }
  }
  EXPECT_GT(lid, 10u);
  fs::remove_all(opt.output_dir);
}

}  // namespace

// Thermal-shock amplitude in the partly heated mercury cylinder
// (configs/mercury_cylinder_3d.yaml). Heat deposited faster than the material can expand
// raises the pressure at constant density by p = Gamma0 rho0 e (Mie-Grueneisen, p_H(rho0) = 0):
// 1.96 * 13540 * 27800 = 7.378e8 Pa on the axis. The relief wave from the edge of the hot core
// (sigma = 2.5 mm) needs about sigma / c0 = 1.7 us to reach the axis, so after a few steps of
// 0.2 us the core still holds that amplitude; later it must relax (the test would fail if
// the heated region never expanded, e.g. a term that does nothing).
// Also: `armando eos shock ... --json` reports the same amplitude.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "armando/case.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/simulation.hpp"

namespace {

namespace fs = std::filesystem;

constexpr double kRho0 = 13540.0, kGamma0 = 1.96, kPeakE = 27800.0;
constexpr double kSigma = 2.5e-3, kCentreZ = 0.08;

struct Core {
  double worst_rel = 0;  // max |p / (Gamma0 rho0 e0_i) - 1| over the core particles
  double mean_ratio = 0;
  std::size_t n = 0;
};

// Core particles: within sigma/2 of the axis, away from the free ends (the end faces relieve
// the pressure from z = 0 and z = 0.16 m, 40 us away at c0).
Core core_pressure(const armando::ParticleSet& ps, const std::vector<double>& e0) {
  Core c;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const double r = std::hypot(ps.x[0][i], ps.x[1][i]);
    if (r > 0.5 * kSigma || std::abs(ps.x[2][i] - kCentreZ) > 0.05) continue;
    // Particles are reordered by cell during the run: the initial energy is found by id.
    const double ratio = ps.p[i] / (kGamma0 * kRho0 * e0[ps.id[i]]);
    c.worst_rel = std::max(c.worst_rel, std::abs(ratio - 1.0));
    c.mean_ratio += ratio;
    ++c.n;
  }
  if (c.n) c.mean_ratio /= static_cast<double>(c.n);
  return c;
}

TEST(ThermalShock, CorePressureIsGammaRhoE) {
  const fs::path cfg = fs::path(ARMANDO_SOURCE_DIR) / "configs" / "mercury_cylinder_3d.yaml";
  armando::Registry& reg = armando::global_registry();
  const armando::Case c = armando::load_case(cfg, {}, reg);
  armando::RunOptions opt;
  opt.output_dir = fs::temp_directory_path() / "armando_thermal_shock_test";
  opt.quiet = true;
  armando::Simulation sim(c, reg, opt);
  const auto& ps = sim.particles();
  std::vector<double> e0(ps.n_real);
  for (std::size_t i = 0; i < ps.n_real; ++i) e0[ps.id[i]] = ps.e[i];
  // The deposit itself: with 12 cell-centred points across, the innermost particles sit at
  // r^2 = 2 (dx/2)^2 from the axis, so they hold peak * exp(-dx^2 / (4 sigma^2)).
  double emax = 0;
  for (double e : e0) emax = std::max(emax, e);
  const double dx = 0.02 / 12.0;
  EXPECT_NEAR(emax, kPeakE * std::exp(-dx * dx / (4.0 * kSigma * kSigma)), 1e-3 * kPeakE);

  for (int s = 0; s < 3; ++s) sim.advance();  // t = 0.6 us
  const Core early = core_pressure(ps, e0);
  std::printf(
      "after 3 steps (%.2g s): %zu core particles, mean p/(G rho0 e0) = %.4f, worst "
      "deviation %.4f; amplitude on the axis %.4g Pa\n",
      sim.time(), early.n, early.mean_ratio, early.worst_rel, kGamma0 * kRho0 * kPeakE);
  ASSERT_GT(early.n, 20u);
  EXPECT_LT(early.worst_rel, 0.03);

  for (int s = 3; s < 40; ++s) sim.advance();  // t = 8 us: past the first relief
  const Core late = core_pressure(ps, e0);
  std::printf("after 40 steps (%.2g s): mean p/(G rho0 e0) = %.4f\n", sim.time(), late.mean_ratio);
  EXPECT_LT(late.mean_ratio, 0.7);
  fs::remove_all(opt.output_dir);
}

// `armando eos` (the command another part of the program provides) gives the same amplitude.
TEST(ThermalShock, EosCommandGivesGammaRhoE) {
  const std::string cmd = std::string("'") + ARMANDO_APP +
                          "' eos shock rho0=13540 c0=1490 gamma0=1.96 s=2.047 "
                          "min_pressure=-1.5e5 viscosity=0 --rho 13540 --e 27800 --json";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  std::array<char, 512> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  const auto at = out.find("\"p\":");
  ASSERT_NE(at, std::string::npos) << out;
  const double p = std::strtod(out.c_str() + at + 4, nullptr);
  EXPECT_NEAR(p, kGamma0 * kRho0 * kPeakE, 1e-9 * kGamma0 * kRho0 * kPeakE) << out;
}

}  // namespace

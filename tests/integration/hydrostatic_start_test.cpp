// Particle regions that start in hydrostatic balance (`hydrostatic_level`): the density is the
// EOS's at the column's pressure (linear and Tait EOS against their closed-form inverses), and
// a ghost tank started so stays at rho g (H - y), where the same tank started at rho0 falls
// and rings with nearly the full hydrostatic amplitude.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "csv_column.hpp"
#include "csv_table.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::column;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

constexpr double kRho0 = 1000, kG = 9.81, kH = 0.2;

std::string tank(const std::string& eos, const std::string& start, long steps) {
  return R"(name: tank
dimension: 2
kernel: cubic_spline
density: continuity
integrator: leapfrog
time: {dt: 5.0e-5, steps: )" +
         std::to_string(steps) + R"(}
materials:
  water: {)" +
         eos + R"(}
particles:
  - {shape: box, min: [0, 0], max: [0.1, 0.2], dx: 0.01, h_factor: 1.3, material: water)" +
         start + R"(}
terms:
  - {type: pressure}
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.0}
  - {type: gravity}
boundaries:
  - {type: ghost, shape: box, min: [0, 0], max: [0.1, 0.3], open: [ymax], gravity: [0, -9.81]}
output:
  checkpoint: false
  writers: [{type: csv, every: 1000000}]
  probes: [{name: floor, type: point, at: [0.05, 0.02], every: 20}]
)";
}

fs::path run_tank(const std::string& name, const std::string& eos, const std::string& start,
                  long steps) {
  const fs::path d = armando::testing::fresh_scratch("armando_hydrostatic_start", name);
  const fs::path c = write_text(d / "tank.yaml", tank(eos, start, steps));
  const auto r = run_command("OMP_NUM_THREADS=1 " + armando_exe() + " run " + c.string() +
                             " --output " + (d / "out").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return d / "out";
}

const std::string kStart = ", hydrostatic_level: 0.2";

}  // namespace

TEST(HydrostaticStart, DensityIsTheEosInverseOfTheColumnPressure) {
  struct Model {
    std::string name, eos;
    double (*rho)(double p);
  };
  const Model models[] = {
      // polynomial, linear: p = a1 (rho/rho0 - 1)
      {"linear", "eos: polynomial, rho0: 1000.0, a1: 4.0e5",
       [](double p) { return kRho0 * (1 + p / 4.0e5); }},
      // Tait: p = B ((rho/rho0)^7 - 1), B = rho0 c0^2 / 7, with a background pressure on top
      {"tait", "eos: tait, rho0: 1000.0, c0: 20.0, background_pressure: 5000.0",
       [](double p) { return kRho0 * std::pow(1 + p / (kRho0 * 400.0 / 7), 1.0 / 7); }},
  };
  for (const auto& m : models) {
    const fs::path out = run_tank(m.name, m.eos, kStart, 1);
    const std::string csv = read_text(out / "tank_000000.csv");
    const auto y = column(csv, "y"), rho = column(csv, "rho");
    ASSERT_EQ(y.size(), 200u) << m.name;
    double spread = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      const double expected = m.rho(kRho0 * kG * (kH - y[i]));
      EXPECT_NEAR(rho[i], expected, 1e-10 * expected) << m.name << " y = " << y[i];
      spread = std::max(spread, std::abs(rho[i] - kRho0));
    }
    EXPECT_GT(spread, 1.0) << m.name;  // the bottom row is compressed, not left at rho0
  }
}

TEST(HydrostaticStart, TankStartedInBalanceStaysThere) {
  const std::string eos = "eos: polynomial, rho0: 1000.0, a1: 4.0e5";
  const double p_exact = kRho0 * kG * (kH - 0.02);
  auto worst = [&](const fs::path& out) {
    const auto probe = armando::testing::read_csv(out / "probe_floor.csv");
    double w = 0;
    for (std::size_t k = 0; k < probe.rows.size(); ++k)
      w = std::max(w, std::abs(probe.at(k, "p") - p_exact) / p_exact);
    return w;
  };
  // 0.04 s: one acoustic period 4 H / c0 of the column.
  const double balanced = worst(run_tank("balanced", eos, kStart, 800));
  const double uniform = worst(run_tank("uniform", eos, "", 800));
  EXPECT_LT(balanced, 0.02) << "hydrostatic start";       // 0.5 % measured
  EXPECT_GT(uniform, 0.5) << "rho0 start (the control)";  // 100 %: p = 0 at step 0
}

TEST(HydrostaticStart, AnEosWithoutSuchADensityIsBadInput) {
  // Ideal gas at e = 0 has p = 0 at every density: no density holds the column.
  const fs::path d = armando::testing::fresh_scratch("armando_hydrostatic_start", "bad");
  const fs::path c = write_text(d / "tank.yaml", tank("eos: ideal_gas, gamma: 1.4", kStart, 1));
  const auto r = run_command(armando_exe() + " check " + c.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("tank.yaml:10:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("hydrostatic_level"), std::string::npos) << r.err;
}

// output.statistics through the real binary: statistics.csv's columns, its totals and extremes
// against an independent computation from the hdf5 snapshot of the same step, the energy
// budget of a gas square falling under gravity (kinetic energy gained = potential energy lost,
// so the total with the potential column stays put), and a restart from a checkpoint that
// continues the file without repeating a row.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "armando/io/particle_file.hpp"
#include "csv_table.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::read_csv;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

// 400 particles of gas (rho 1, e 0.01: c = 0.075) falling freely with g = 2 for 0.4 s:
// the square gains v = 0.8 and loses 0.16 m of height, the kinetic energy goes from 0 to
// 0.32 J/m per kg, ten times the whole internal energy. The predictor-corrector keeps x, v
// and e at the same time (leap-frog's stored v lags half a step, which shows in this
// diagnostic as an O(dt) offset M g v dt/2). Measured: |E - E0| <= 2.5e-8 of the kinetic
// energy gained; the kinetic energy is 0.27 % above the free fall's (the square spreads).
std::string falling_case(const std::string& output_extra) {
  return R"(name: falling
dimension: 2
kernel: cubic_spline
nnps: linked_list
density: continuity
integrator: predictor_corrector
time: {dt: 4.0e-3, steps: 100}
materials:
  gas: {eos: ideal_gas, gamma: 1.4, rho0: 1.0}
particles:
  - {shape: box, min: [0, 0], max: [0.2, 0.2], dx: 0.01, rho: 1.0, e: 0.01, h_factor: 1.3}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 2.0}
  - {type: gravity, g: [0, -2, 0]}
output:
  statistics: {every: 10}
)" + output_extra;
}

fs::path scratch(const std::string& name) {
  return armando::testing::fresh_scratch("armando_statistics_test", name);
}

armando::testing::CommandResult run(const fs::path& case_file, const fs::path& out,
                                    const std::string& extra = "") {
  return run_command("OMP_NUM_THREADS=1 " + armando_exe() + " run " + case_file.string() +
                     " --output " + out.string() + " --quiet " + extra);
}

}  // namespace

TEST(Statistics, ColumnsAndTotalsMatchTheSnapshot) {
  const fs::path d = scratch("totals");
  const fs::path c =
      write_text(d / "falling.yaml",
                 falling_case("  checkpoint: false\n  writers: [{type: hdf5, every: 50}]\n"));
  const auto r = run(c, d / "out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = read_csv(d / "out" / "statistics.csv");
  for (const char* col : {"step",
                          "time",
                          "dt",
                          "mass",
                          "momentum_x",
                          "momentum_y",
                          "momentum_z",
                          "kinetic",
                          "internal",
                          "potential",
                          "total",
                          "rho_min",
                          "rho_min_id",
                          "rho_max",
                          "rho_max_id",
                          "p_min",
                          "p_max",
                          "speed_min",
                          "speed_max",
                          "e_min",
                          "e_max",
                          "temperature_min",
                          "temperature_max",
                          "neighbours_min",
                          "neighbours_mean",
                          "neighbours_max",
                          "wall_s",
                          "particle_steps_per_s"})
    EXPECT_NE(t.col(col), static_cast<std::size_t>(-1)) << col;
  ASSERT_EQ(t.rows.size(), 11u);  // steps 0, 10, ..., 100
  for (std::size_t k = 0; k < t.rows.size(); ++k)
    EXPECT_EQ(t.at(k, "step"), 10.0 * static_cast<double>(k));

  // Step 50 from the snapshot, summed here.
  const std::size_t row = 5;
  ASSERT_EQ(t.at(row, "step"), 50.0);
  const armando::ParticleSet ps = armando::read_particle_file(d / "out" / "falling_000050.h5");
  ASSERT_EQ(ps.n_real, 400u);
  double mass = 0, px = 0, py = 0, kin = 0, internal = 0, pot = 0, rho_max = -1;
  std::uint64_t rho_max_id = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    mass += ps.m[i];
    px += ps.m[i] * ps.v[0][i];
    py += ps.m[i] * ps.v[1][i];
    kin += 0.5 * ps.m[i] * (ps.v[0][i] * ps.v[0][i] + ps.v[1][i] * ps.v[1][i]);
    internal += ps.m[i] * ps.e[i];
    pot += ps.m[i] * 2.0 * ps.x[1][i];  // -m g.x with g = (0, -2)
    if (ps.rho[i] > rho_max) rho_max = ps.rho[i], rho_max_id = ps.id[i];
  }
  const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::abs(b); };
  EXPECT_TRUE(near(t.at(row, "mass"), mass)) << t.at(row, "mass") << " vs " << mass;
  EXPECT_TRUE(near(t.at(row, "momentum_y"), py)) << t.at(row, "momentum_y") << " vs " << py;
  EXPECT_NEAR(t.at(row, "momentum_x"), px, 1e-12 * std::abs(py));
  EXPECT_TRUE(near(t.at(row, "kinetic"), kin)) << t.at(row, "kinetic") << " vs " << kin;
  EXPECT_TRUE(near(t.at(row, "internal"), internal));
  EXPECT_TRUE(near(t.at(row, "potential"), pot)) << t.at(row, "potential") << " vs " << pot;
  EXPECT_EQ(t.at(row, "rho_max"), rho_max);
  EXPECT_EQ(t.at(row, "rho_max_id"), static_cast<double>(rho_max_id));
  EXPECT_TRUE(std::isnan(t.at(row, "temperature_max")));  // no specific heat: no temperature
  EXPECT_GT(t.at(row, "neighbours_min"), 0.0);
  EXPECT_LE(t.at(row, "neighbours_min"), t.at(row, "neighbours_mean"));
  EXPECT_LE(t.at(row, "neighbours_mean"), t.at(row, "neighbours_max"));
  EXPECT_GT(t.at(row, "particle_steps_per_s"), 0.0);
}

TEST(Statistics, FallingSquareConservesTotalEnergyWithThePotential) {
  const fs::path d = scratch("energy");
  const fs::path c =
      write_text(d / "falling.yaml", falling_case("  checkpoint: false\n  writers: []\n"));
  const auto r = run(c, d / "out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = read_csv(d / "out" / "statistics.csv");
  ASSERT_EQ(t.rows.size(), 11u);
  const std::size_t last = t.rows.size() - 1;
  const double gained = t.at(last, "kinetic") - t.at(0, "kinetic");
  const double lost = t.at(0, "potential") - t.at(last, "potential");
  // Free fall: v = g t = 0.8, KE = 0.5 M v^2 with M = 0.04 kg/m.
  EXPECT_NEAR(t.at(last, "kinetic"), 0.5 * 0.04 * 0.64, 0.01 * 0.5 * 0.04 * 0.64);
  EXPECT_NEAR(gained, lost, 0.02 * gained);
  double worst = 0;
  for (std::size_t k = 0; k <= last; ++k)
    worst = std::max(worst, std::abs(t.at(k, "total") - t.at(0, "total")));
  RecordProperty("energy_drift_over_kinetic_gain", std::to_string(worst / gained));
  EXPECT_LT(worst, 1e-6 * gained) << "worst |E - E0| = " << worst << ", KE gained " << gained;
  EXPECT_NEAR(t.at(last, "momentum_y"), -0.04 * 0.8, 1e-9 * 0.04 * 0.8);
}

TEST(Statistics, RestartContinuesTheFileWithoutRepeatingRows) {
  const fs::path d = scratch("restart");
  const std::string out_cfg = "  checkpoint_every: 25\n  writers: []\n";
  const fs::path c = write_text(d / "falling.yaml", falling_case(out_cfg));
  ASSERT_EQ(run(c, d / "whole").exit_code, 0);
  ASSERT_EQ(run(c, d / "cut").exit_code, 0);
  // Continue from step 25 in the same folder: rows 30..100 are written again, once.
  const auto r = run(c, d / "cut", "--restart " + (d / "cut" / "checkpoint_000025.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto whole = read_csv(d / "whole" / "statistics.csv");
  const auto cut = read_csv(d / "cut" / "statistics.csv");
  ASSERT_EQ(cut.rows.size(), whole.rows.size());
  const std::size_t wall = whole.col("wall_s");
  for (std::size_t k = 0; k < whole.rows.size(); ++k)
    for (std::size_t j = 0; j < wall; ++j)  // everything before the timings, bit for bit
      if (!(std::isnan(cut.rows[k][j]) && std::isnan(whole.rows[k][j]))) {
        EXPECT_EQ(cut.rows[k][j], whole.rows[k][j]) << "row " << k << " column " << whole.names[j];
      }
}

TEST(Statistics, BadEveryIsBadInputNamingTheLine) {
  const fs::path d = scratch("bad");
  std::string text = falling_case("  writers: []\n");
  text.replace(text.find("{every: 10}"), 11, "{every: 0}");
  const fs::path c = write_text(d / "falling.yaml", text);
  const auto r = run_command(armando_exe() + " check " + c.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("falling.yaml:17:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("every"), std::string::npos) << r.err;
}

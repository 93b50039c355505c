// The temperature output: T = t0 + (e - e_ref(rho))/c_v with the material's reference
// temperature t0 (default 293.15 K), and temperature_rise = T - t0, through the real binary.
// A +200 K deposit in mercury at room temperature reads 493.15 K (not the 200 K of e/c_v).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "csv_column.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::column;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

// A mercury column at rest, rho0, heated uniformly by `rise` K; zero steps (the initial
// snapshot only).
std::vector<std::vector<double>> run_column(const std::string& name,
                                            const std::string& material_extra, double rise) {
  const fs::path d =
      fs::temp_directory_path() / ("armando_temperature_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  const std::string text = R"(
name: column
dimension: 1
density: continuity
time: {dt: 1.0e-8, steps: 1}
materials:
  mercury: {eos: shock, rho0: 13540, c0: 1490, gamma0: 1.96, s: 2.047, specific_heat: 139)" +
                           material_extra + R"(}
particles:
  - {shape: box, min: [0], max: [0.01], dx: 1.0e-3, h_factor: 1.3, temperature_rise: )" +
                           std::to_string(rise) + R"(}
terms: [{type: pressure}]
output:
  checkpoint: false
  writers: [{type: csv, every: 1}]
)";
  const fs::path c = write_text(d / "case.yaml", text);
  const auto r = run_command(armando_exe() + " run " + c.string() + " --quiet --steps 0 --output " +
                             (d / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read_text(d / "out" / "column_000000.csv");
  fs::remove_all(d);
  return {column(csv, "temperature"), column(csv, "temperature_rise"), column(csv, "e")};
}

}  // namespace

TEST(Temperature, DepositAboveRoomTemperature) {
  const auto t = run_column("default", "", 200.0);
  ASSERT_EQ(t[0].size(), 10u);
  for (std::size_t i = 0; i < t[0].size(); ++i) {
    EXPECT_NEAR(t[2][i], 139.0 * 200.0, 1e-9);
    EXPECT_NEAR(t[0][i], 493.15, 1e-9);  // t0 = 293.15 K by default
    EXPECT_NEAR(t[1][i], 200.0, 1e-9);
  }
}

TEST(Temperature, MaterialReferenceTemperature) {
  const auto t = run_column("t0", ", t0: 630", 0.0);
  ASSERT_EQ(t[0].size(), 10u);
  for (std::size_t i = 0; i < t[0].size(); ++i) {
    EXPECT_NEAR(t[0][i], 630.0, 1e-9);
    EXPECT_NEAR(t[1][i], 0.0, 1e-9);
  }
}

// A heating term with nothing to heat it is bad input (exit 2 from `check` and `run`, naming
// the term and its line), and the run summary reports the energy the sources deposited.
// The sources here are a test plugin (tests/heating/test_power_source.cpp): a uniform power
// density in a time window.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("armando_heating_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A mercury column 0.01 m long (100 particles, volume per unit section 0.01 m), at rest;
// the heating term on line 16. `sources` is the YAML of the sources: key (or "").
std::string column_case(const std::string& sources) {
  return std::string("plugins: ['") + ARMANDO_TEST_POWER_SOURCE + "']\n" +           // 1
         "name: column\n"                                                            // 2
         "dimension: 1\n"                                                            // 3
         "density: continuity\n"                                                     // 4
         "integrator: predictor_corrector\n"                                         // 5
         "time: {dt: 1.0e-8, steps: 100}\n"                                          // 6
         "materials:\n"                                                              // 7
         "  mercury: {eos: shock, rho0: 13540, c0: 1490, gamma0: 1.96, s: 2.047,\n"  // 8
         "            specific_heat: 139}\n"                                         // 9
         "particles:\n"                                                              // 10
         "  - {shape: box, min: [0], max: [0.01], dx: 1.0e-4, h_factor: 1.3}\n"      // 11
         "output:\n"                                                                 // 12
         "  checkpoint: false\n"                                                     // 13
         "  writers: [{type: csv, every: 100}]\n"                                    // 14
         "terms:\n"                                                                  // 15
         "  - {type: heating}\n"                                                     // 16
         "  - {type: pressure}\n" +                                                  // 17
         sources;
}

double json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  EXPECT_NE(at, std::string::npos) << key << " not in " << json;
  if (at == std::string::npos) return 0.0;
  return std::strtod(json.c_str() + at + key.size() + 3, nullptr);
}

// Sum of m e over a CSV snapshot (columns found by name).
double internal_energy(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::istringstream head(line);
  int ce = -1, cm = -1;
  for (int k = 0; std::getline(head, cell, ','); ++k) {
    if (cell == "e") ce = k;
    if (cell == "m") cm = k;
  }
  double total = 0.0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    double e = 0.0, m = 0.0;
    for (int k = 0; std::getline(row, cell, ','); ++k) {
      if (k == ce) e = std::stod(cell);
      if (k == cm) m = std::stod(cell);
    }
    total += m * e;
  }
  return total;
}

void expect_refused(const std::string& name, const std::string& sources, const std::string& why) {
  const fs::path d = scratch(name);
  const fs::path c = write_text(d / "case.yaml", column_case(sources));
  for (const std::string cmd : {" check ", " run "}) {
    const std::string tail = cmd == " run " ? " --quiet --output " + (d / "out").string() : "";
    const auto res = run_command(armando_exe() + cmd + c.string() + tail);
    EXPECT_EQ(res.exit_code, 2) << cmd << res.out << res.err;
    EXPECT_NE(res.err.find("case.yaml:16:"), std::string::npos) << cmd << res.err;
    EXPECT_NE(res.err.find("term 'heating'"), std::string::npos) << cmd << res.err;
    EXPECT_NE(res.err.find(why), std::string::npos) << cmd << res.err;
  }
}

}  // namespace

TEST(HeatingSupply, HeatingTermWithoutSourcesIsBadInput) {
  expect_refused("none", "", "the case lists no sources");
}

TEST(HeatingSupply, SourcesThatNeverAddPowerAreBadInput) {
  expect_refused("cold", "sources: [{type: test_power, heats: false}]\n",
                 "none of its sources adds heating power ('test_power')");
}

// q = 1e12 W/m^3 over the first 0.5 us of a 1 us run, in a column of 0.01 m (per unit
// section): 1e12 * 0.01 * 5e-7 = 5000 J/m^2, in the summary and in the particles' energy
// (predictor-corrector: e at whole steps; the material barely moves, p ~ 1 MPa).
TEST(HeatingSupply, SummaryReportsTheDepositedEnergy) {
  const fs::path d = scratch("deposit");
  const fs::path c = write_text(
      d / "case.yaml", column_case("sources: [{type: test_power, q: 1.0e12, t_end: 5.0e-7}]\n"));
  const auto r =
      run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                  (d / "out").string() + " --summary-json " + (d / "summary.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double deposited = json_number(read_text(d / "summary.json"), "source_energy_J");
  // The power is per volume, sum of (m/rho) q: the column's ends expand a little (1e-6).
  EXPECT_NEAR(deposited, 5000.0, 1e-5 * 5000.0);
  const double gained = internal_energy(read_text(d / "out" / "column_000100.csv")) -
                        internal_energy(read_text(d / "out" / "column_000000.csv"));
  EXPECT_NEAR(gained, deposited, 1e-3 * deposited);
}

// Defaults that differ from the legacy code are stated where a user looks: `armando describe`
// names the legacy value beside the default (smoothing/density factor, XSPH epsilon), the
// ideal gas's shift sign, the artificial heat's pair choice and the material's t0.
#include <gtest/gtest.h>

#include <string>

#include "run_command.hpp"

using armando::testing::armando_exe;
using armando::testing::run_command;

namespace {

std::string describe(const std::string& what) {
  const auto r = run_command(armando_exe() + " describe " + what);
  EXPECT_EQ(r.exit_code, 0) << what << r.err;
  return r.out;
}

void expect_has(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in\n" << text;
}

}  // namespace

TEST(DescribeDefaults, SmoothingFactorNamesTheBookValue) {
  const std::string out = describe("smoothing/density");
  expect_has(out, "default 1.2");
  expect_has(out, "2.0");
  expect_has(out, "legacy");
}

TEST(DescribeDefaults, XsphEpsilonNamesTheBookValue) {
  const std::string out = describe("term/xsph");
  expect_has(out, "default 0.5");
  expect_has(out, "0.3");
  expect_has(out, "legacy");
}

TEST(DescribeDefaults, IdealGasShiftIsAdded) {
  expect_has(describe("eos/ideal_gas"), "(gamma-1) rho e + pressure_shift");
}

TEST(DescribeDefaults, ArtificialHeatOnApproachingPairs) {
  const std::string out = describe("term/artificial_heat");
  expect_has(out, "pairs");
  expect_has(out, "default approaching");
}

TEST(DescribeDefaults, MaterialReferenceTemperature) {
  const auto r = run_command(armando_exe() + " describe --all");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  expect_has(r.out, "t0");
  expect_has(r.out, "293.15");
}

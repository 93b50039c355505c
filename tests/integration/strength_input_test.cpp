// Strength models in a case, through the real binary: bad input is exit 2 with the place,
// the key and the valid choices; the deviatoric stress is checkpointed (a restart continues
// bit for bit) and written.
#include <gtest/gtest.h>

#include <string>

#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::fresh_scratch;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

std::string bar_case(const std::string& material_extra, const std::string& terms,
                     long checkpoint_every = 0) {
  return R"(name: bar
dimension: 1
density: continuity
time: {dt: 5.0e-9, steps: 40}
materials:
  steel:
    eos: polynomial
    rho0: 7850
    a1: 160.0e9
    b0: 2.0
)" + material_extra +
         R"(
particles:
  - {shape: box, min: [-0.005], max: [0.005], dx: 1.0e-4, h_factor: 1.4, material: steel,
     heat_peak_e: 2.0e4, heat_sigma: 1.0e-3, heat_centre: [0.0]}
terms: )" +
         terms + R"(
output:
  checkpoint: true
  checkpoint_every: )" +
         std::to_string(checkpoint_every) + R"(
  writers: [{type: csv, every: 40}]
)";
}

armando::testing::CommandResult check(const std::string& name, const std::string& text) {
  return armando::testing::check_case("armando_strength_input", name, text);
}

const std::string stress_terms = "[{type: stress}]";

}  // namespace

TEST(StrengthInput, UnknownTypeNamesTheChoices) {
  const auto r =
      check("unknown", bar_case("    strength: {type: elastc, shear_modulus: 80e9}", stress_terms));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("case.yaml:11"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'elastic'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("elastic, johnson_cook, von_mises"), std::string::npos) << r.err;
}

TEST(StrengthInput, MissingParameterIsNamed) {
  const auto r = check(
      "missing", bar_case("    strength: {type: von_mises, shear_modulus: 80e9}", stress_terms));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("yield_stress"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("case.yaml:11"), std::string::npos) << r.err;
}

TEST(StrengthInput, JohnsonCookNeedsTheSpecificHeat) {
  const auto r = check(
      "jc", bar_case("    strength: {type: johnson_cook, shear_modulus: 80e9, A: 3e8, B: 3e8, n: "
                     "0.3, C: 0.01, m: 1, T_melt: 1800}",
                     stress_terms));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("specific_heat"), std::string::npos) << r.err;
}

TEST(StrengthInput, ASolidNeedsAStressTerm) {
  const auto r = check("noterm", bar_case("    strength: {type: elastic, shear_modulus: 80e9}",
                                          "[{type: pressure}]"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("'stress'"), std::string::npos) << r.err;
}

// `stress` uses sigma = -p I + S: a `pressure` term beside it would add -grad p twice.
TEST(StrengthInput, PressureBesideStressIsRefusedAtItsLine) {
  const std::string text = bar_case("    strength: {type: elastic, shear_modulus: 80e9}",
                                    "\n  - {type: stress}\n  - {type: pressure}");
  const auto r = check("twice", text);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("case.yaml:17"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("terms[1].type"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'stress' (terms[0], line 16)"), std::string::npos) << r.err;
  // The run refuses it too, before any step.
  const fs::path d = fresh_scratch("armando_strength_input", "twice_run");
  const fs::path c = write_text(d / "case.yaml", text);
  const auto run = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                               (d / "out").string());
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("count twice"), std::string::npos) << run.err;
  // Each alone is accepted (the fluid bar with `pressure`, the solid with `stress`).
  EXPECT_EQ(check("fluid", bar_case("", "[{type: pressure}]")).exit_code, 0);
  EXPECT_EQ(
      check("solid", bar_case("    strength: {type: elastic, shear_modulus: 80e9}", stress_terms))
          .exit_code,
      0);
}

TEST(StrengthInput, RestartFromACheckpointContinuesBitForBit) {
  const fs::path d = fresh_scratch("armando_strength_input", "restart");
  const std::string text =
      bar_case("    strength: {type: von_mises, shear_modulus: 80e9, yield_stress: 2.0e8}",
               stress_terms, 20);
  const fs::path c = write_text(d / "case.yaml", text);
  auto r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                       (d / "full").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                  (d / "second").string() + " --restart " +
                  (d / "full" / "checkpoint_000020.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string a = read_text(d / "full" / "bar_000040.csv");
  const std::string b = read_text(d / "second" / "bar_000040.csv");
  EXPECT_NE(a.find("S_xx"), std::string::npos);
  EXPECT_NE(a.find("plastic_strain"), std::string::npos);
  EXPECT_EQ(a, b);
  // The pulse (2e4 J/kg: about 2 GPa of thermal pressure) yields the steel.
  EXPECT_NE(a.find("plastic"), std::string::npos);
}

// Two halves of a steel bar pulled apart at 2 x 5 m/s: the tension at the middle,
// rho c_L v = 7850 * 5.9e3 * 5 = 2.3e8 Pa, breaks a 1e8 Pa tensile strength and not a 5e8 one;
// the run summary counts the failed particles.
long failed_after_pull(const std::string& name, const std::string& strength) {
  const fs::path d = fresh_scratch("armando_strength_input", name);
  const std::string text = R"(name: pull
dimension: 1
density: continuity
time: {dt: 5.0e-9, steps: 100}
materials:
  steel:
    eos: polynomial
    rho0: 7850
    a1: 160.0e9
    strength: )" + strength +
                           R"(
particles:
  - {shape: box, min: [-0.005], max: [0.0], dx: 1.0e-4, h_factor: 1.4, material: steel, v: [-5.0]}
  - {shape: box, min: [0.0], max: [0.005], dx: 1.0e-4, h_factor: 1.4, material: steel, v: [5.0]}
terms: [{type: stress}]
output:
  checkpoint: false
  writers: [{type: csv, every: 100}]
)";
  const fs::path c = write_text(d / "case.yaml", text);
  const auto r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                             (d / "out").string() + " --summary-json " + (d / "s.json").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string j = read_text(d / "s.json");
  const auto at = j.find("\"failed_particles\": ");
  EXPECT_NE(at, std::string::npos) << j;
  if (at == std::string::npos) return -1;
  return std::stol(j.substr(at + 20));
}

TEST(StrengthFailure, TensionBeyondTheStrengthFailsAndIsCounted) {
  EXPECT_GT(
      failed_after_pull("weak", "{type: elastic, shear_modulus: 80e9, tensile_strength: 1e8}"), 0);
  EXPECT_EQ(
      failed_after_pull("strong", "{type: elastic, shear_modulus: 80e9, tensile_strength: 5e8}"),
      0);
}

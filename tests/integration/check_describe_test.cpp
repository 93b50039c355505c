// `armando check` rejects what `run` rejects (it constructs every model), and `describe`
// loads --plugin libraries, lists a category's models and hints at ARMANDO_PLUGIN_PATH.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

const std::string kPlugin = std::string(ARMANDO_BAD_PLUGIN_DIR) + "/libmaterial_term_plugin.so";

fs::path case_with_term_material(const fs::path& dir, const std::string& material) {
  return write_text(dir / "case.yaml", "dimension: 2\nplugins: [" + kPlugin + R"(]
time: {dt: 1.0e-6, steps: 1}
materials:
  gas: {eos: ideal_gas, rho0: 1, gamma: 1.4}
particles:
  - {shape: box, min: [0, 0], max: [0.1, 0.1], dx: 0.02, material: gas, e: 1}
terms:
  - {type: pressure}
  - {type: material_term, material: )" + material +
                                           R"(}
output: {writers: []}
)");
}

TEST(Check, RejectsWhatTheRunRejectsWithTheCaseLine) {
  const fs::path dir =
      fs::temp_directory_path() / ("armando_check_models_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path bad = case_with_term_material(dir, "water");
  const auto check = run_command(armando_exe() + " check " + bad.string());
  const auto run = run_command(armando_exe() + " run " + bad.string() + " --output " +
                               (dir / "out").string() + " --quiet");
  EXPECT_EQ(check.exit_code, 2) << check.out << check.err;
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  // terms[1] is on line 10 of the case.
  const std::string where = bad.string() + ":10:";
  for (const auto* r : {&check, &run}) {
    EXPECT_NE(r->err.find(where), std::string::npos) << r->err;
    EXPECT_NE(r->err.find("material 'water' is not one of the case's (gas)"), std::string::npos)
        << r->err;
  }
  const fs::path good = case_with_term_material(dir, "gas");
  const auto ok = run_command(armando_exe() + " check " + good.string());
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find(": ok"), std::string::npos) << ok.out;
  fs::remove_all(dir);
}

// A writer's field list is checked before step 0 against the fields the run will have (the
// models' too: temperature from specific_heat), at the line of the misspelt name.
TEST(Check, RejectsAnUnknownWriterFieldAtItsLine) {
  const fs::path dir =
      fs::temp_directory_path() / ("armando_check_writer_fields_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto write_case = [&](const std::string& field) {
    return write_text(dir / "case.yaml", R"(dimension: 2
time: {dt: 1.0e-6, steps: 1}
materials:
  gas: {eos: ideal_gas, rho0: 1, gamma: 1.4, specific_heat: 718}
particles:
  - {shape: box, min: [0, 0], max: [0.1, 0.1], dx: 0.02, material: gas, e: 1}
terms:
  - {type: pressure}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 1,
       fields: [position, )" + field + R"(]}
)");
  };
  const fs::path bad = write_case("pressure");
  const auto check = run_command(armando_exe() + " check " + bad.string());
  const auto run = run_command(armando_exe() + " run " + bad.string() + " --output " +
                               (dir / "out").string() + " --quiet");
  for (const auto* r : {&check, &run}) {
    EXPECT_EQ(r->exit_code, 2) << r->out << r->err;
    EXPECT_NE(r->err.find(bad.string() + ":13:"), std::string::npos) << r->err;
    EXPECT_NE(r->err.find("'pressure' is not a known field"), std::string::npos) << r->err;
    EXPECT_NE(r->err.find("known: position"), std::string::npos) << r->err;
    EXPECT_NE(r->err.find("temperature"), std::string::npos) << r->err;  // listed as valid
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "case_000000.csv"));
  const fs::path good = write_case("temperature");
  const auto ok = run_command(armando_exe() + " check " + good.string());
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  const auto ran = run_command(armando_exe() + " run " + good.string() + " --output " +
                               (dir / "out2").string() + " --quiet");
  EXPECT_EQ(ran.exit_code, 0) << ran.err;
  fs::remove_all(dir);
}

TEST(Describe, LoadsPluginListsCategoriesAndHints) {
  auto r = run_command(armando_exe() + " describe --plugin " + kPlugin + " term/material_term");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("the material this term acts on"), std::string::npos) << r.out;

  r = run_command(armando_exe() + " describe term/material_term");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("ARMANDO_PLUGIN_PATH"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--plugin"), std::string::npos) << r.err;

  r = run_command(armando_exe() + " describe eos");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* n : {"eos/shock", "eos/ideal_gas", "eos/polynomial", "eos/puff"})
    EXPECT_NE(r.out.find(n), std::string::npos) << n << "\n" << r.out;

  // A category with no model loaded says so instead of printing nothing.
  r = run_command(armando_exe() + " describe source");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(r.out.empty());
  EXPECT_NE(r.out.find("source"), std::string::npos) << r.out;

  r = run_command(armando_exe() + " describe --plugin");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace

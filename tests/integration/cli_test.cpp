// The armando command: exit codes and the precision of its error messages.
#include <gtest/gtest.h>

#include <filesystem>

#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("armando_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A valid 1D case; tests break one line of it.
std::string good_case() {
  return "name: tube\n"                                                       // 1
         "dimension: 1\n"                                                     // 2
         "kernel: cubic_spline\n"                                             // 3
         "density: summation\n"                                               // 4
         "time:\n"                                                            // 5
         "  dt: 0.005\n"                                                      // 6
         "  steps: 2\n"                                                       // 7
         "materials:\n"                                                       // 8
         "  gas: {eos: ideal_gas, gamma: 1.4}\n"                              // 9
         "particles:\n"                                                       // 10
         "  - {shape: box, min: [0], max: [1], dx: 0.01, e: 2.5, h: 0.02}\n"  // 11
         "terms:\n"                                                           // 12
         "  - {type: pressure}\n"                                             // 13
         "  - {type: artificial_viscosity, alpha: 1.0}\n";                    // 14
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

armando::testing::CommandResult check(const std::string& text, const std::string& extra = "") {
  const fs::path f = write_text(scratch() / "case.yaml", text);
  return run_command(armando_exe() + " check " + f.string() + " " + extra);
}

}  // namespace

TEST(Cli, GoodCasePassesCheck) {
  const auto r = check(good_case());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ok"), std::string::npos);
}

TEST(Cli, MisspeltModelKeyPointsAtLineAndSuggests) {
  const auto r = check(replace(good_case(), "alpha: 1.0", "alpah: 1.0"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("case.yaml:14:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'alpah'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'alpha'?"), std::string::npos) << r.err;
}

TEST(Cli, MisspeltSectionKeyPointsAtLineAndSuggests) {
  const auto r = check(replace(good_case(), "  steps: 2", "  stpes: 2"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("case.yaml:7:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'steps'?"), std::string::npos) << r.err;
}

TEST(Cli, MisspeltTopLevelKey) {
  const auto r = check(replace(good_case(), "density: summation", "densty: summation"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("case.yaml:4:1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'density'?"), std::string::npos) << r.err;
}

TEST(Cli, UnknownPluginNameListsChoices) {
  const auto r = check(replace(good_case(), "eos: ideal_gas", "eos: ideal_gsa"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("case.yaml:9:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("eos 'ideal_gsa' is not a known eos"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'ideal_gas'?"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("shock"), std::string::npos) << r.err;
}

TEST(Cli, WrongTypeIsNamed) {
  const auto r = check(replace(good_case(), "gamma: 1.4", "gamma: fast"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("case.yaml:9:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'gamma' must be a real number, got 'fast'"), std::string::npos) << r.err;
}

TEST(Cli, OutOfRangeIsNamed) {
  const auto r = check(replace(good_case(), "dx: 0.01", "dx: -0.01"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("case.yaml:11:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("out of range"), std::string::npos) << r.err;
}

TEST(Cli, MissingRequiredKeyIsNamed) {
  const auto r = check(replace(good_case(), "  gas: {eos: ideal_gas, gamma: 1.4}\n",
                               "  hg: {eos: shock, rho0: 13540, gamma0: 1.96, s: 2.047}\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("case.yaml:9:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("needs parameter 'c0'"), std::string::npos) << r.err;
}

TEST(Cli, YamlSyntaxErrorHasLocation) {
  const auto r = check(replace(good_case(), "  steps: 2", "  steps: [2"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("case.yaml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("YAML syntax error"), std::string::npos) << r.err;
}

TEST(Cli, SetOverridesAnyKeyAndPrintFillsDefaults) {
  const auto r = check(good_case(), "--set time.dt=1e-7 --set terms.1.beta=3 --print");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("dt: 1e-07"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("beta: 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("eta2: 0.01"), std::string::npos) << r.out;  // a default filled in
  EXPECT_NE(r.out.find("courant: 0.3"), std::string::npos) << r.out;
  // The printed case is itself a valid case.
  const fs::path f = write_text(scratch() / "printed.yaml", r.out);
  const auto again = run_command(armando_exe() + " check " + f.string());
  EXPECT_EQ(again.exit_code, 0) << again.err;
}

TEST(Cli, SetWithBadKeyIsBadInput) {
  const auto r = check(good_case(), "--set time.stpes=3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("did you mean 'steps'?"), std::string::npos) << r.err;
}

TEST(Cli, RunWritesSummaryJson) {
  const fs::path d = scratch();
  const fs::path f = write_text(d / "tube.yaml", good_case());
  const auto r =
      run_command(armando_exe() + " run " + f.string() + " --output " + (d / "out").string() +
                  " --steps 3 --summary-json " + (d / "summary.json").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string json = armando::testing::read_text(d / "summary.json");
  for (const char* key :
       {"\"particles\": 100", "\"steps\": 3", "\"wall_s\"", "\"particle_steps_per_s\"",
        "\"mean_neighbours\"", "\"pairs_per_s\"", "\"peak_rss_bytes\"", "\"ghosts\"", "\"phases\"",
        "\"neighbours\"", "\"density\"", "\"eos\"", "\"forces\"", "\"integration\"",
        "\"boundaries\"", "\"sources\"", "\"output\""})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  EXPECT_NE(r.out.find("output written to"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "out" / "armando.log"));
}

TEST(Cli, UnstableRunStopsWithStepParticleAndField) {
  const fs::path d = scratch();
  // dt far beyond the CFL limit: the run must stop with a precise message, exit 1.
  const fs::path f = write_text(d / "tube.yaml", replace(good_case(), "dt: 0.005", "dt: 0.5"));
  const auto r = run_command(armando_exe() + " run " + f.string() + " --output " +
                             (d / "bad").string() + " --steps 20");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("exceeds the CFL limit"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("step "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("particle "), std::string::npos) << r.err;
}

TEST(Cli, HelpVersionAndUnknownCommand) {
  for (const char* sub : {"run", "check", "plugins", "describe", "eos", "spray"}) {
    const auto r = run_command(armando_exe() + " " + sub + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub << r.err;
    EXPECT_NE(r.out.find("usage"), std::string::npos) << sub << r.out;
  }
  auto r = run_command(armando_exe() + " --version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("armando "), std::string::npos);
  r = run_command(armando_exe() + " rnu");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command 'rnu'"), std::string::npos);
}

TEST(Cli, PluginsListsCategoryNameAndLibrary) {
  const auto r = run_command(armando_exe() + " plugins");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("eos/shock"), std::string::npos);
  EXPECT_NE(r.out.find("libarmando_eos.so"), std::string::npos);
  EXPECT_NE(r.out.find("kernel/cubic_spline"), std::string::npos);
}

TEST(Cli, DescribeShockListsParametersWithUnits) {
  const auto r = run_command(armando_exe() + " describe eos/shock");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* p :
       {"rho0", "c0", "gamma0", "s", "min_pressure", "viscosity", "kg/m^3", "m/s", "Pa"})
    EXPECT_NE(r.out.find(p), std::string::npos) << p << "\n" << r.out;
  const auto bad = run_command(armando_exe() + " describe eos/shok");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("did you mean 'shock'?"), std::string::npos) << bad.err;
}

TEST(Cli, UnwritableOutputFolderFailsBeforeTheRun) {
  const fs::path d = scratch();
  const fs::path f = write_text(d / "tube.yaml", good_case());
  const auto r =
      run_command(armando_exe() + " run " + f.string() + " --output /proc/armando_no_such");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("/proc/armando_no_such"), std::string::npos) << r.err;
}

TEST(Cli, MissingCaseFileAndBadOptions) {
  auto r = run_command(armando_exe() + " run /nonexistent/case.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/case.yaml"), std::string::npos) << r.err;
  r = run_command(armando_exe() + " run --steps many x.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--steps"), std::string::npos) << r.err;
}

// A region's initial velocity profile (v_profile_s, v_profile_f: v f(s), s along
// v_profile_axis), through the real binary: the written initial state carries v f(x) with f
// linear between the points and constant beyond them; malformed tables are exit 2 naming
// the file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "csv_column.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::column;
using armando::testing::fresh_scratch;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

std::string gas_case(const std::string& profile) {
  return R"(name: slab
dimension: 2
time: {dt: 1.0e-6, steps: 1}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: box, min: [0.0, 0.0], max: [1.0, 0.1], dx: 0.05, material: gas, e: 1.0,
     v: [0.0, 2.0], )" +
         profile + R"(}
terms: [{type: pressure}]
output:
  checkpoint: false
  writers: [{type: csv, every: 1}]
)";
}

armando::testing::CommandResult run(const std::string& name, const std::string& text) {
  const fs::path d = fresh_scratch("armando_velocity_profile", name);
  const fs::path c = write_text(d / "case.yaml", text);
  return run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                     (d / "out").string());
}

}  // namespace

TEST(VelocityProfile, ScalesTheVelocityByTheTabulatedFactor) {
  const fs::path d = fresh_scratch("armando_velocity_profile", "ok");
  const fs::path c =
      write_text(d / "case.yaml", gas_case("v_profile_s: [0.2, 0.6], v_profile_f: [0.0, 1.0]"));
  const auto r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                             (d / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string t = read_text(d / "out" / "slab_000000.csv");
  const auto x = column(t, "x"), vx = column(t, "vx"), vy = column(t, "vy");
  ASSERT_EQ(x.size(), 40u);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = x[i] <= 0.2 ? 0.0 : x[i] >= 0.6 ? 1.0 : (x[i] - 0.2) / 0.4;
    EXPECT_NEAR(vy[i], 2.0 * f, 1e-12) << "x = " << x[i];
    EXPECT_EQ(vx[i], 0.0);
  }
  fs::remove_all(d);
}

TEST(VelocityProfile, AlongAnotherAxis) {
  const fs::path d = fresh_scratch("armando_velocity_profile", "axis");
  const fs::path c = write_text(
      d / "case.yaml",
      gas_case("v_profile_s: [0.0, 0.1], v_profile_f: [1.0, 3.0], v_profile_axis: [0, 1]"));
  const auto r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                             (d / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string t = read_text(d / "out" / "slab_000000.csv");
  const auto y = column(t, "y"), vy = column(t, "vy");
  for (std::size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(vy[i], 2.0 * (1.0 + 20.0 * y[i]), 1e-12);
  fs::remove_all(d);
}

TEST(VelocityProfile, MalformedTablesAreBadInput) {
  struct Bad {
    const char* profile;
    const char* key;
    const char* message;
  };
  for (const Bad& b :
       {Bad{"v_profile_s: [0.0, 1.0], v_profile_f: [1.0]", "v_profile_f",
            "needs one factor per point of v_profile_s (2), has 1"},
        Bad{"v_profile_s: [0.5, 0.1], v_profile_f: [1.0, 2.0]", "v_profile_s",
            "positions must increase"},
        Bad{"v_profile_s: [0.5], v_profile_f: [1.0]", "v_profile_s", "needs at least two points"},
        Bad{"v_profile_s: [0, 1], v_profile_f: [1, 2], v_profile_axis: [0, 0]", "v_profile_axis",
            "must not be zero"}}) {
    const auto r = run("bad", gas_case(b.profile));
    EXPECT_EQ(r.exit_code, 2) << b.profile << "\n" << r.err;
    EXPECT_NE(r.err.find("case.yaml:8:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(b.key), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << r.err;
  }
}

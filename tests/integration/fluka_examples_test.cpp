// The example cases' FLUKA binnings (configs/data/*.bnn) are the output of armando's own
// USRBIN writer for the generators in usrbin_samples.hpp: regenerate them and compare byte
// for byte (ARMANDO_WRITE_EXAMPLE_BINNINGS=1 rewrites them). The beam-spot case runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "armando/fluka/usrbin.hpp"
#include "run_command.hpp"
#include "usrbin_samples.hpp"

namespace {

namespace fs = std::filesystem;
using namespace armando;

const fs::path kData = fs::path(ARMANDO_SOURCE_DIR) / "configs" / "data";

void check_example(const std::string& name, const fluka::Usrbin& u, fluka::Form form) {
  const std::string bytes = form == fluka::Form::text
                                ? fluka::format_usrbin_text(u)
                                : fluka::format_usrbin_binary(u, form == fluka::Form::merged);
  if (std::getenv("ARMANDO_WRITE_EXAMPLE_BINNINGS")) fluka::write_usrbin(kData / name, u, form);
  EXPECT_EQ(armando::testing::read_text(kData / name), bytes)
      << name
      << " differs from the writer's output; regenerate with "
         "ARMANDO_WRITE_EXAMPLE_BINNINGS=1";
  // And it reads back as what was written.
  const fluka::Usrbin r = fluka::read_usrbin(kData / name);
  ASSERT_EQ(r.detectors.size(), u.detectors.size());
  EXPECT_EQ(r.form, form);
  EXPECT_NEAR(r.detectors[0].integral(), u.detectors[0].integral(),
              1e-6 * u.detectors[0].integral());
}

TEST(FlukaExamples, BinningsAreTheWritersOutput) {
  check_example("thermal_shock_slab.bnn", armando::testing::thermal_shock_slab(),
                fluka::Form::binary);
  check_example("gaussian_spot.bnn", armando::testing::gaussian_spot(), fluka::Form::merged);
  check_example("../legacy_examples/graphite_wave/graphite_section.bnn",
                armando::testing::graphite_section(), fluka::Form::binary);
  check_example("../legacy_examples/mercury_curtain/mercury_curtain.bnn",
                armando::testing::mercury_curtain(), fluka::Form::binary);
}

TEST(FlukaExamples, BeamSpotCaseRunsAndInspects) {
  using armando::testing::armando_exe;
  using armando::testing::run_command;
  const fs::path out =
      fs::temp_directory_path() / ("armando_fluka_spot_" + std::to_string(::getpid()));
  fs::remove_all(out);
  auto r = run_command(armando_exe() + " run " +
                       (fs::path(ARMANDO_SOURCE_DIR) / "configs" / "fluka_spot_3d.yaml").string() +
                       " --steps 3 --output " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  fs::remove_all(out);
  r = run_command(armando_exe() + " inspect fluka " + (kData / "gaussian_spot.bnn").string() +
                  " --at 0,0,0.1 --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"mesh\": \"R-Z\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"form\": \"merged\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"errors\": {"), std::string::npos) << r.out;
}

}  // namespace

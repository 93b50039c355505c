// The progress line of a run on a 50-column terminal (a pseudo-terminal from util-linux's
// `script`): each redraw fits in 49 columns, so nothing wraps or piles up, it shows the step
// out of the total and the remaining time, and the log file keeps whole plain lines.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

TEST(ProgressTty, FitsA50ColumnTerminalAndTheLogKeepsWholeLines) {
  if (run_command("command -v script").exit_code != 0) GTEST_SKIP() << "no 'script' (util-linux)";
  const fs::path d = armando::testing::fresh_scratch("armando_progress_tty_test", "run");
  const fs::path c = write_text(d / "tube.yaml", R"(name: tube
dimension: 1
kernel: cubic_spline
density: summation
time: {dt: 0.001, steps: 40, print_every: 5}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: box, min: [0], max: [1], dx: 0.01, e: 2.5, h: 0.02}
terms: [{type: pressure}]
output:
  checkpoint_every: 20
  writers: [{type: csv, every: 10}]
)");
  const std::string cmd =
      armando_exe() + " run " + c.string() + " --output " + (d / "out").string();
  const auto r = run_command("COLUMNS=50 OMP_NUM_THREADS=1 script -qec '" + cmd + "' /dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  // The terminal's output: redraws separated by '\r'.
  std::size_t redraws = 0;
  std::stringstream ss(r.out);
  for (std::string piece; std::getline(ss, piece, '\r');) {
    if (piece.rfind("step ", 0) != 0) continue;
    ++redraws;
    EXPECT_LE(piece.size(), 49u) << piece;
    EXPECT_NE(piece.find(" of 40"), std::string::npos) << piece;
    EXPECT_NE(piece.find("ETA "), std::string::npos) << piece;
  }
  EXPECT_EQ(redraws, 8u) << r.out;
  const std::string log = read_text(d / "out" / "armando.log");
  EXPECT_NE(log.find("step 20 of 40  t 2.0000e-02 s  dt 1.000e-03 s  elapsed "), std::string::npos)
      << log;
  EXPECT_NE(log.find("[snapshot+checkpoint]"), std::string::npos) << log;
  EXPECT_EQ(log.find('\r'), std::string::npos);
}

// One run per output folder: a lock with the pid while a run lives, and a folder holding an
// earlier run's outputs refused unless --overwrite clears them (or a restart continues it).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

std::string small_case(long steps) {
  return R"(
name: small
dimension: 1
density: summation
time: {dt: 0.001, steps: )" +
         std::to_string(steps) + R"(}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: box, min: [0], max: [1], dx: 0.01, e: 2.5, h: 0.02}
terms: [{type: pressure}]
output: {checkpoint_every: 2, writers: [{type: csv, every: 2}]}
)";
}

std::string run_in(const fs::path& c, const fs::path& out, const std::string& extra = "") {
  return "OMP_NUM_THREADS=1 " + armando_exe() + " run " + c.string() + " --quiet --output " +
         out.string() + " " + extra;
}

}  // namespace

TEST(OutputFolder, EarlierRunIsRefusedAndOverwriteClearsIt) {
  const fs::path d = armando::testing::fresh_scratch("armando_outdir", "again");
  const fs::path longer = write_text(d / "long.yaml", small_case(6));
  const fs::path shorter = write_text(d / "short.yaml", small_case(2));
  const fs::path out = d / "out";
  auto r = run_command(run_in(longer, out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "checkpoint_000006.h5"));
  write_text(out / "notes.txt", "mine\n");
  const std::string before = read_text(out / "small_000006.csv");

  r = run_command(run_in(shorter, out));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("output folder '" + out.string() + "' holds the outputs of an earlier run"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--overwrite"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(out / "small_000006.csv"), before) << "a refused run touched the folder";

  r = run_command(run_in(shorter, out, "--overwrite"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // No stale file of the longer run survives beside the new ones; other files stay.
  EXPECT_FALSE(fs::exists(out / "checkpoint_000006.h5"));
  EXPECT_FALSE(fs::exists(out / "small_000006.csv"));
  EXPECT_TRUE(fs::exists(out / "checkpoint_000002.h5"));
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
  EXPECT_FALSE(fs::exists(out / "armando.lock")) << "the lock outlived the run";
}

TEST(OutputFolder, SecondRunIsRefusedWhileTheFirstHoldsTheLock) {
  const fs::path d = armando::testing::fresh_scratch("armando_outdir", "lock");
  const fs::path c = write_text(d / "long.yaml", small_case(100000000));
  const fs::path out = d / "out";
  const pid_t pid = armando::testing::spawn_run(c, out);
  ASSERT_GE(pid, 0);
  for (int t = 0; t < 600 && !fs::exists(out / "checkpoint_000002.h5"); ++t)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  // Even --overwrite does not take a folder from a live run.
  const auto r = run_command(run_in(c, out, "--overwrite --steps 2"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("in use by the run with pid " + std::to_string(pid)), std::string::npos)
      << r.err;
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  // The killed run's lock file is left behind, but it holds no lock any more.
  const auto after = run_command(run_in(c, out, "--overwrite --steps 2"));
  EXPECT_EQ(after.exit_code, 0) << after.err;
}

// Restart from an HDF5 snapshot (close to the uninterrupted run, not bit for bit: the
// integrator's half-step state is not in a snapshot), and the stop-by-signal message, which
// names the checkpoint it wrote and claims none when checkpoints are off.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "armando/io/checkpoint.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("armando_snaprestart_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A 2D gas patch with a hot core, expanding; fixed dt, HDF5 snapshots every 10 steps.
std::string blast(const std::string& writer_extra = "", const std::string& output_extra = "") {
  return R"(
name: blast
dimension: 2
density: continuity
integrator: leapfrog
time: {dt: 1.0e-4, steps: 30}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: sphere, centre: [0, 0], radius: 0.1, dx: 0.01, rho: 1.0, e: 1.0,
     heat_peak_e: 20.0, heat_sigma: 0.02, heat_centre: [0, 0]}
terms: [{type: pressure}, {type: artificial_viscosity}]
output:
  checkpoint_every: 10
)" + output_extra +
         R"(
  writers: [{type: hdf5, every: 10)" +
         writer_extra + "}]\n";
}

TEST(SnapshotRestart, ContinuesCloseToTheUninterruptedRun) {
  const fs::path d = scratch("close");
  const fs::path c = write_text(d / "blast.yaml", blast());
  const std::string run = armando_exe() + " run " + c.string();
  auto r = run_command(run + " --quiet --output " + (d / "full").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_command(run + " --output " + (d / "again").string() + " --restart " +
                  (d / "full" / "blast_000010.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("restarting from snapshot"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not bit for bit"), std::string::npos) << r.err;

  armando::CheckpointState sa, sb;
  const auto a = armando::read_checkpoint(d / "full" / "checkpoint_000030.h5", sa);
  const auto b = armando::read_checkpoint(d / "again" / "checkpoint_000030.h5", sb);
  EXPECT_EQ(sb.step, 30);
  EXPECT_NEAR(sb.time, sa.time, 1e-15);
  ASSERT_EQ(a.n_real, b.n_real);
  // Over the 20 steps after the snapshot the restarted run's particles stay within 5 % of
  // the distance they moved of the uninterrupted run's, and densities within 1 % (measured:
  // 2.5 % and 0.33 %, from the integrator's fresh first step; a restart that lost the
  // velocities or the time would be off by the whole motion).
  double dx_max = 0, drho_max = 0, moved = 0;
  const auto i0 = armando::read_checkpoint(d / "full" / "checkpoint_000010.h5", sa);
  for (std::size_t i = 0; i < a.n_real; ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    dx_max = std::max(dx_max, std::hypot(a.x[0][i] - b.x[0][i], a.x[1][i] - b.x[1][i]));
    drho_max = std::max(drho_max, std::abs(a.rho[i] - b.rho[i]) / a.rho[i]);
  }
  for (std::size_t i = 0; i < i0.n_real; ++i)
    for (std::size_t j = 0; j < a.n_real; ++j)
      if (a.id[j] == i0.id[i])
        moved = std::max(moved, std::hypot(a.x[0][j] - i0.x[0][i], a.x[1][j] - i0.x[1][i]));
  EXPECT_GT(moved, 1e-4) << "the gas barely moved (dx = 0.01 m): the test would prove nothing";
  EXPECT_LT(dx_max, 0.05 * moved) << "max position difference";
  EXPECT_LT(drho_max, 0.01) << "max relative density difference";
  std::printf("snapshot restart: max |dx| %.3g m (moved %.3g m), max drho/rho %.3g\n", dx_max,
              moved, drho_max);
}

TEST(SnapshotRestart, ASnapshotWithoutTheStateIsRefused) {
  const fs::path d = scratch("partial");
  const fs::path c = write_text(d / "blast.yaml", blast(", fields: [rho, p]"));
  const std::string run = armando_exe() + " run " + c.string() + " --quiet";
  auto r = run_command(run + " --output " + (d / "full").string() + " --steps 10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_command(run + " --output " + (d / "again").string() + " --restart " +
                  (d / "full" / "blast_000010.h5").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("blast_000010.h5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a restart needs position, velocity"), std::string::npos) << r.err;
}

// Runs the case until SIGTERM; returns stderr.
std::string stopped_by_sigterm(const fs::path& c, const fs::path& out) {
  const fs::path err = out.parent_path() / (out.filename().string() + ".err");
  const pid_t pid = fork();
  if (pid == 0) {
    if (!std::freopen(err.c_str(), "w", stderr)) _exit(126);
    const std::string exe = armando_exe();
    execl(exe.c_str(), exe.c_str(), "run", c.c_str(), "--output", out.c_str(), "--quiet", "--steps",
          "1000000", static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status;
  return read_text(err);
}

TEST(SignalStop, MessageNamesTheCheckpointOrSaysThereIsNone) {
  const fs::path d = scratch("signal");
  const std::string err = stopped_by_sigterm(write_text(d / "on.yaml", blast()), d / "on");
  const auto at = err.find("checkpoint " + (d / "on").string() + "/checkpoint_");
  ASSERT_NE(at, std::string::npos) << err;
  const std::string named = err.substr(at + 11, err.find(' ', at + 11) - at - 11);
  EXPECT_TRUE(fs::exists(named)) << named;
  EXPECT_NE(err.find("--restart " + named), std::string::npos) << err;

  const std::string off =
      stopped_by_sigterm(write_text(d / "off.yaml", blast("", "  checkpoint: false\n")), d / "off");
  EXPECT_NE(off.find("no checkpoint written"), std::string::npos) << off;
  EXPECT_EQ(off.find("checkpoint " + (d / "off").string()), std::string::npos) << off;
  for (const auto& e : fs::directory_iterator(d / "off"))
    EXPECT_NE(e.path().filename().string().rfind("checkpoint_", 0), 0u) << e.path();
}

}  // namespace

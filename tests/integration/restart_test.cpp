// Checkpoints and restarts: a run restarted from step k ends bit for bit equal to the
// uninterrupted run; a run killed with SIGKILL leaves every earlier file readable; SIGTERM
// finishes the step and writes a checkpoint.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <random>
#include <thread>

#include "armando/io/atomic_file.hpp"
#include "armando/io/checkpoint.hpp"
#include "armando/io/particle_file.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("armando_restart_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A 2D gas patch with a hot core: it expands, so every term and the reordering do work.
std::string blast_case(const std::string& dt, const std::string& extra_output = "") {
  return R"(
name: blast
dimension: 2
kernel: cubic_spline
nnps: {type: linked_list, reorder_every: 7}
density: continuity
smoothing: rate
integrator: leapfrog
time: {dt: )" +
         dt + R"(, steps: 30, courant: 0.25}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: sphere, centre: [0, 0], radius: 0.1, dx: 0.01, rho: 1.0, e: 1.0,
     heat_peak_e: 20.0, heat_sigma: 0.02, heat_centre: [0, 0], h_factor: 1.3}
terms:
  - {type: pressure}
  - {type: artificial_viscosity}
  - {type: artificial_heat}
  - {type: xsph, epsilon: 0.3}
output:
  checkpoint_every: 10
  writers:
    - {type: csv, every: 30}
)" + extra_output;
}

void expect_bit_for_bit_restart(const std::string& dt) {
  const fs::path d = scratch("bfb_" + dt);
  const fs::path c = write_text(d / "blast.yaml", blast_case(dt));
  const std::string run = armando_exe() + " run " + c.string() + " --quiet";

  auto r = run_command(run + " --output " + (d / "full").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_command(run + " --output " + (d / "first").string() + " --steps 10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(d / "first" / "checkpoint_000010.h5"));
  r = run_command(run + " --output " + (d / "second").string() + " --restart " +
                  (d / "first" / "checkpoint_000010.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const std::string a = read_text(d / "full" / "blast_000030.csv");
  const std::string b = read_text(d / "second" / "blast_000030.csv");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b) << "restarted run differs from the uninterrupted one";

  // The final checkpoints hold the same state, bit for bit, field by field.
  armando::CheckpointState sa, sb;
  const armando::ParticleSet pa = armando::read_checkpoint(d / "full" / "checkpoint_000030.h5", sa);
  const armando::ParticleSet pb =
      armando::read_checkpoint(d / "second" / "checkpoint_000030.h5", sb);
  EXPECT_EQ(sa.step, 30);
  EXPECT_EQ(sb.step, 30);
  EXPECT_EQ(std::memcmp(&sa.time, &sb.time, sizeof(double)), 0);
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_EQ(pa.rho, pb.rho);
  EXPECT_EQ(pa.e, pb.e);
  EXPECT_EQ(pa.h, pb.h);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(pa.x[k], pb.x[k]);
    EXPECT_EQ(pa.v[k], pb.v[k]);
  }
  EXPECT_EQ(pa.id, pb.id);
  // And the physics moved: the state differs from the initial one.
  const std::string initial = read_text(d / "full" / "blast_000000.csv");
  EXPECT_NE(initial.substr(initial.find('\n')), a.substr(a.find('\n')));
}

}  // namespace

TEST(Restart, FixedStepContinuesBitForBit) { expect_bit_for_bit_restart("1.0e-4"); }

TEST(Restart, CflStepContinuesBitForBit) { expect_bit_for_bit_restart("0"); }

TEST(Restart, SigkillLeavesEveryEarlierFileReadable) {
  const fs::path d = scratch("kill");
  const std::string many = R"(
name: blast
dimension: 2
nnps: {type: linked_list}
density: continuity
time: {dt: 1.0e-5, steps: 100000}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: box, min: [0, 0], max: [0.3, 0.3], dx: 0.005, rho: 1.0, e: 1.0}
terms: [{type: pressure}, {type: artificial_viscosity}]
output:
  checkpoint_every: 5
  writers:
    - {type: hdf5, every: 3}
    - {type: ensight, every: 4}
    - {type: csv, every: 6}
)";
  const fs::path c = write_text(d / "kill.yaml", many);
  std::mt19937 rng(static_cast<unsigned>(::getpid()));
  std::uniform_int_distribution<int> wait_ms(0, 900);
  for (int round = 0; round < 3; ++round) {
    const fs::path out = d / ("out" + std::to_string(round));
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const std::string exe = armando_exe();
      execl(exe.c_str(), exe.c_str(), "run", c.c_str(), "--output", out.c_str(), "--quiet",
            static_cast<char*>(nullptr));
      _exit(127);
    }
    // Kill at a random moment after the first checkpoint exists (a loaded machine may take
    // a while to start the run).
    for (int t = 0; t < 600 && !fs::exists(out / "checkpoint_000005.h5"); ++t)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms(rng)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";

    int checkpoints = 0, snapshots = 0;
    fs::path last_checkpoint;
    long last_step = -1;
    for (const auto& e : fs::directory_iterator(out)) {
      const fs::path p = e.path();
      if (armando::is_temporary_name(p)) continue;  // an unfinished write: never a final name
      if (p.extension() == ".h5" && p.filename().string().rfind("checkpoint_", 0) == 0) {
        armando::CheckpointState st;
        EXPECT_NO_THROW(armando::read_checkpoint(p, st)) << p;
        ++checkpoints;
        if (st.step > last_step) {
          last_step = st.step;
          last_checkpoint = p;
        }
      } else if (p.extension() == ".h5") {
        EXPECT_NO_THROW(armando::read_particle_file(p)) << p;
        ++snapshots;
      }
    }
    EXPECT_GT(checkpoints, 0) << "no checkpoint was written before the kill";
    EXPECT_GT(snapshots, 0);
    // The newest checkpoint continues.
    if (!last_checkpoint.empty()) {
      const auto r = run_command(
          armando_exe() + " run " + c.string() + " --quiet --output " + (out / "again").string() +
          " --restart " + last_checkpoint.string() + " --steps " + std::to_string(last_step + 2));
      EXPECT_EQ(r.exit_code, 0) << r.err;
    }
  }
}

TEST(Restart, SigtermFinishesStepAndWritesCheckpoint) {
  const fs::path d = scratch("term");
  const fs::path c = write_text(d / "blast.yaml", blast_case("1.0e-4"));
  const fs::path out = d / "out";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string exe = armando_exe();
    execl(exe.c_str(), exe.c_str(), "run", c.c_str(), "--output", out.c_str(), "--quiet", "--steps",
          "1000000", static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  long newest = -1;
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("checkpoint_", 0) == 0 && e.path().extension() == ".h5") {
      armando::CheckpointState st;
      armando::read_checkpoint(e.path(), st);
      newest = std::max(newest, st.step);
    }
  }
  EXPECT_GT(newest, 0) << "no checkpoint after SIGTERM";
}

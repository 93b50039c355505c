// Fault injection: a write failure of any writer, the checkpoint or the log, at several
// points of a run, ends with exit 1 and a message naming the file (never a signal), leaves
// no temporary behind, and every file already written reads back.
//
// Failures come from a file-size limit (RLIMIT_FSIZE; writes past it fail with EFBIG), with
// SIGXFSZ ignored by the parent and with its default action (armando ignores it itself), and
// from /dev/full.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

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

struct Outcome {
  bool signaled = false;
  int code = -1;  // exit code, or the signal
  std::string err;
};

// armando with a file-size limit; stderr through a pipe (a pipe has no size limit).
Outcome run_limited(const std::vector<std::string>& args, rlim_t limit, bool ignore_xfsz) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 2);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    close(fds[0]);
    close(fds[1]);
    std::signal(SIGXFSZ, ignore_xfsz ? SIG_IGN : SIG_DFL);
    setenv("OMP_NUM_THREADS", "1", 1);
    const rlimit rl{limit, limit};
    setrlimit(RLIMIT_FSIZE, &rl);
    std::vector<char*> argv;
    const std::string exe = armando_exe();
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  close(fds[1]);
  Outcome o;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;)
    o.err.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  o.signaled = WIFSIGNALED(status);
  o.code = o.signaled ? WTERMSIG(status) : WEXITSTATUS(status);
  return o;
}

// Every final file in `dir` is complete: checkpoints and snapshots read back, the EnSight
// and XDMF indexes name only files that exist, and no temporary is left.
void expect_everything_reads_back(const fs::path& dir, const std::string& context) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const fs::path p = e.path();
    const std::string n = p.filename().string();
    SCOPED_TRACE(context + ": " + n);
    EXPECT_FALSE(armando::is_temporary_name(p)) << "temporary left behind";
    if (p.extension() == ".h5") {
      if (n.rfind("checkpoint_", 0) == 0 || n.rfind("postmortem_", 0) == 0) {
        armando::CheckpointState st;
        EXPECT_NO_THROW(armando::read_checkpoint(p, st));
      } else {
        EXPECT_NO_THROW(armando::read_particle_file(p));
        for (const long step : armando::snapshot_steps(p))
          EXPECT_NO_THROW(armando::read_snapshot(p, step)) << step;
      }
    } else if (p.extension() == ".csv") {
      const std::string t = read_text(p);
      EXPECT_FALSE(t.empty());
      EXPECT_EQ(t.back(), '\n');
    } else if (p.extension() == ".xdmf") {
      const std::string t = read_text(p);
      EXPECT_NE(t.find("</Xdmf>"), std::string::npos);
      const std::regex ref(R"(>([^<>:]+\.h5):)");
      for (std::sregex_iterator it(t.begin(), t.end(), ref), end; it != end; ++it)
        EXPECT_TRUE(fs::exists(dir / (*it)[1].str())) << (*it)[1].str();
    } else if (p.extension() == ".case") {
      const std::string t = read_text(p);
      const auto at = t.find("filename numbers:");
      ASSERT_NE(at, std::string::npos);
      std::istringstream in(t.substr(at + 17));
      const std::string stem = p.stem().string();
      for (long step; in >> step;) {
        char num[32];
        std::snprintf(num, sizeof num, "%06ld", step);
        EXPECT_TRUE(fs::exists(dir / (stem + "." + num + ".geo"))) << step;
      }
    }
  }
}

std::string faulty_case(const std::string& writers) {
  return R"(
name: fault
dimension: 2
density: continuity
time: {dt: 1.0e-5, steps: 12, print_every: 1}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: box, min: [0, 0], max: [0.2, 0.2], dx: 0.01, rho: 1.0, e: 1.0}
terms: [{type: pressure}]
output:
  checkpoint_every: 4
  writers: )" +
         writers + "\n";
}

// Limits from 2 KiB doubling until the run completes; each run that fails must fail cleanly.
// Returns the messages of the failed runs.
std::vector<std::string> ladder(const std::string& label, const std::string& writers,
                                bool ignore_xfsz) {
  const fs::path d = armando::testing::fresh_scratch("armando_faults", label);
  const fs::path c = write_text(d / "fault.yaml", faulty_case(writers));
  std::vector<std::string> failures;
  bool completed = false;
  for (rlim_t limit = 2048; limit <= (8u << 20) && !completed; limit *= 2) {
    const fs::path out = d / ("out_" + std::to_string(limit));
    const Outcome o =
        run_limited({"run", c.string(), "--quiet", "--output", out.string()}, limit, ignore_xfsz);
    const std::string ctx = label + " limit " + std::to_string(limit);
    EXPECT_FALSE(o.signaled) << ctx << ": killed by signal " << o.code << "\n" << o.err;
    if (o.signaled) break;
    if (o.code == 0) {
      completed = true;
    } else {
      EXPECT_EQ(o.code, 1) << ctx << "\n" << o.err;
      // The message names a file in the output folder and the system's reason.
      EXPECT_NE(o.err.find("armando: error: "), std::string::npos) << ctx << "\n" << o.err;
      EXPECT_NE(o.err.find(out.string() + "/"), std::string::npos) << ctx << "\n" << o.err;
      EXPECT_TRUE(o.err.find("File too large") != std::string::npos ||
                  o.err.find("file-size limit") != std::string::npos)
          << ctx << "\n"
          << o.err;
      failures.push_back(o.err);
    }
    if (fs::exists(out)) expect_everything_reads_back(out, ctx);
  }
  EXPECT_TRUE(completed) << label << ": never completed, even with 8 MiB files";
  return failures;
}

bool any_names(const std::vector<std::string>& msgs, const std::string& what) {
  for (const auto& m : msgs)
    if (m.find(what) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(FaultInjection, CsvWriter) {
  const auto f = ladder("csv", "[{type: csv, every: 3}]", true);
  EXPECT_TRUE(any_names(f, ".csv'")) << "no run failed writing a csv file";
}

TEST(FaultInjection, Checkpoint) {
  const auto f = ladder("checkpoint", "[]", true);
  EXPECT_TRUE(any_names(f, "checkpoint_000004.h5'")) << "no run failed writing a checkpoint";
}

TEST(FaultInjection, Hdf5WriterPerSnapshot) {
  const auto f = ladder("h5", "[{type: hdf5, every: 3}]", true);
  EXPECT_TRUE(any_names(f, "fault_0")) << "no run failed writing a snapshot";
}

TEST(FaultInjection, Hdf5WriterOneFilePerRunKeepsEarlierSnapshots) {
  const auto f = ladder("h5run", "[{type: hdf5, every: 3, per_snapshot: false}]", true);
  EXPECT_TRUE(any_names(f, "fault.h5'")) << "no run failed writing the run file";
  // Some run stopped after earlier snapshots: the run file keeps them.
  EXPECT_TRUE(any_names(f, "the file keeps the ")) << "no run kept earlier snapshots";
}

TEST(FaultInjection, EnsightWriter) {
  const auto f = ladder("ensight", "[{type: ensight, every: 3, format: ascii}]", true);
  EXPECT_TRUE(any_names(f, ".geo'") || any_names(f, ".rho'")) << "no run failed on a data file";
}

TEST(FaultInjection, DefaultSigxfszDoesNotKill) {
  // The parent leaves SIGXFSZ at its default action: armando must not die of it.
  const auto f = ladder("sigxfsz", "[{type: csv, every: 3}]", false);
  EXPECT_FALSE(f.empty());
}

TEST(FaultInjection, LogOnAFullDisk) {
  const fs::path d = armando::testing::fresh_scratch("armando_faults", "log");
  const fs::path c = write_text(d / "fault.yaml", faulty_case("[{type: csv, every: 3}]"));
  fs::create_directories(d / "out");
  fs::create_symlink("/dev/full", d / "out" / "armando.log");
  const auto r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                             (d / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write the log '" + (d / "out" / "armando.log").string()),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(FaultInjection, SummaryJsonOnAFullDisk) {
  const fs::path d = armando::testing::fresh_scratch("armando_faults", "json");
  const fs::path c = write_text(d / "fault.yaml", faulty_case("[{type: csv, every: 3}]"));
  const auto r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                             (d / "out").string() + " --summary-json /dev/full");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("'/dev/full'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  // The device itself is untouched (a rename over it would replace it for root).
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  expect_everything_reads_back(d / "out", "json");
  EXPECT_TRUE(fs::exists(d / "out" / "fault_000012.csv"));
}

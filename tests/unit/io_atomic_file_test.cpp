// Files appear complete or not at all: atomic writes, clear errors, and a writer killed with
// SIGKILL at random moments never leaves a damaged file under a final name.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "../io/io_test_util.hpp"
#include "armando/error.hpp"
#include "armando/io/atomic_file.hpp"
#include "armando/io/checkpoint.hpp"
#include "armando/io/particle_file.hpp"

namespace fs = std::filesystem;
using namespace armando;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(AtomicFile, WritesUnderTheFinalNameOnlyAtCommit) {
  const fs::path dir = test::scratch_dir("atomic_basic");
  const fs::path p = dir / "out.txt";
  {
    AtomicFile f(p);
    f.write("hello ");
    EXPECT_FALSE(fs::exists(p));
    EXPECT_TRUE(fs::exists(f.temporary_path()));
    EXPECT_EQ(f.temporary_path().parent_path(), dir) << "same folder, so rename is atomic";
    EXPECT_TRUE(is_temporary_name(f.temporary_path()));
    f.write("world");
    f.commit();
    EXPECT_FALSE(fs::exists(f.temporary_path()));
  }
  EXPECT_EQ(read_text(p), "hello world");
  {  // abandoned: the old content stays, the temporary goes
    AtomicFile f(p);
    f.write("half");
  }
  EXPECT_EQ(read_text(p), "hello world");
  write_file_atomic(p, "replaced");
  EXPECT_EQ(read_text(p), "replaced");
  const auto n = std::distance(fs::directory_iterator(dir), fs::directory_iterator());
  EXPECT_EQ(n, 1);
}

TEST(AtomicFile, TemporaryNames) {
  EXPECT_EQ(temporary_path_for("/a/b/jet.case").parent_path(), fs::path("/a/b"));
  EXPECT_TRUE(is_temporary_name(temporary_path_for("/a/b/jet.case")));
  EXPECT_TRUE(is_temporary_name(".x.h5.tmp.77"));
  EXPECT_FALSE(is_temporary_name("jet.case"));
  EXPECT_FALSE(is_temporary_name(".hidden"));
  EXPECT_FALSE(is_temporary_name(".x.tmp.abc"));
}

TEST(AtomicFile, UnwritableFolderIsAClearError) {
  const fs::path dir = test::scratch_dir("atomic_errors");
  write_file_atomic(dir / "file", "x");
  try {
    write_file_atomic(dir / "file" / "below.txt", "x");
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "file" / "below.txt").string()), std::string::npos)
        << e.what();
  }
  try {
    check_writable_dir(dir / "file" / "out");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "file" / "out").string()), std::string::npos)
        << e.what();
  }
  try {
    check_writable_dir(dir / "file");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a folder"), std::string::npos) << e.what();
  }
  check_writable_dir(dir / "new" / "nested");
  EXPECT_TRUE(fs::is_directory(dir / "new" / "nested"));
  EXPECT_TRUE(fs::is_empty(dir / "new" / "nested")) << "the probe is removed";
}

// A full disk, made by a file size limit in a child process: the write fails with a
// RunError naming the file, and no final file appears.
TEST(AtomicFile, FullDiskIsARunErrorAndLeavesNoFinalFile) {
  const fs::path dir = test::scratch_dir("atomic_full");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    rlimit lim{64 * 1024, 64 * 1024};
    setrlimit(RLIMIT_FSIZE, &lim);
    std::signal(SIGXFSZ, SIG_IGN);
    int failures = 0;
    try {
      write_file_atomic(dir / "big.txt", std::string(1 << 20, 'x'));
    } catch (const RunError& e) {
      failures += std::string(e.what()).find("big.txt") != std::string::npos;
    }
    try {
      write_particle_file(dir / "big.h5", test::sample_particles(20000, 3), {});
    } catch (const RunError& e) {
      failures += std::string(e.what()).find("big.h5") != std::string::npos;
    }
    _exit(failures == 2 ? 0 : 1);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "both writes must fail with a RunError naming the file";
  EXPECT_FALSE(fs::exists(dir / "big.txt"));
  EXPECT_FALSE(fs::exists(dir / "big.h5"));
  EXPECT_TRUE(fs::is_empty(dir)) << "temporaries are removed on error";
}

// What the killed writer writes, as a function of its counter i.
ParticleSet snapshot_for(long i) {
  ParticleSet ps = test::sample_particles(20000, 3);
  for (std::size_t j = 0; j < ps.size(); ++j)
    ps.rho[j] = static_cast<double>(i) + static_cast<double>(j);
  return ps;
}
std::string text_for(long i) {
  return std::string(200000 + static_cast<std::size_t>(i), 'a' + static_cast<char>(i % 26));
}

[[noreturn]] void write_forever(const fs::path& dir) {
  for (long i = 0;; ++i) {
    const ParticleSet ps = snapshot_for(i);
    write_particle_file(dir / ("snap_" + std::to_string(i) + ".h5"), ps, {"water"});
    write_file_atomic(dir / ("text_" + std::to_string(i) + ".txt"), text_for(i));
    CheckpointState st;
    st.step = i;
    write_checkpoint(dir / "checkpoint.h5", ps, st);  // the same name, replaced each time
  }
}

TEST(AtomicFile, SigkillAtRandomMomentsLeavesOnlyCompleteFiles) {
  std::mt19937 rng(std::random_device{}());
  std::size_t complete = 0, temporaries = 0;
  for (int round = 0; round < 6; ++round) {
    const fs::path dir = test::scratch_dir("atomic_sigkill_" + std::to_string(round));
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) write_forever(dir);
    std::this_thread::sleep_for(std::chrono::milliseconds(100 + rng() % 400));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer must still be running when killed";
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (is_temporary_name(name)) {
        ++temporaries;
        continue;
      }
      ++complete;
      SCOPED_TRACE(e.path().string());
      if (name == "checkpoint.h5") {
        CheckpointState st;
        const ParticleSet ps = read_checkpoint(e.path(), st);
        ASSERT_EQ(ps.size(), 20000u);
        EXPECT_EQ(ps.rho[7], static_cast<double>(st.step) + 7);
      } else if (name.rfind("snap_", 0) == 0) {
        const long i = std::stol(name.substr(5));
        std::vector<std::string> mats;
        const ParticleSet ps = read_particle_file(e.path(), &mats);
        EXPECT_EQ(ps.rho, snapshot_for(i).rho);
        EXPECT_EQ(mats, std::vector<std::string>{"water"});
      } else if (name.rfind("text_", 0) == 0) {
        EXPECT_EQ(read_text(e.path()), text_for(std::stol(name.substr(5))));
      } else {
        ADD_FAILURE() << "unexpected file " << name;
      }
    }
    // The newest HDF5 file read by an independent reader too.
    long newest = -1;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("snap_", 0) == 0 && !is_temporary_name(name))
        newest = std::max(newest, std::stol(name.substr(5)));
    }
    if (newest >= 0) {
      int st = 0;
      test::run_capture(
          "/usr/bin/python3 -c \"import h5py,sys; f=h5py.File(sys.argv[1],'r'); "
          "assert f['/particles/rho'].shape == (20000,)\" " +
              (dir / ("snap_" + std::to_string(newest) + ".h5")).string(),
          &st);
      EXPECT_EQ(st, 0) << "h5py cannot read snap_" << newest;
    }
  }
  EXPECT_GT(complete, 0u) << "the writer never finished a file: the test proved nothing";
  std::cout << "complete files checked: " << complete << ", temporaries left: " << temporaries
            << "\n";
}

}  // namespace

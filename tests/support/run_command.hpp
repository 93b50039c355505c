// Run a shell command in tests and capture its exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace armando::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline CommandResult run_command(const std::string& cmd) {
  static int counter = 0;
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("armando_test_cmd_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  const auto out = dir / "out", err = dir / "err";
  const std::string full = cmd + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(full.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(out);
  r.err = read_text(err);
  std::filesystem::remove_all(dir);
  return r;
}

// The armando executable of this build.
inline std::string armando_exe() { return ARMANDO_APP; }

// Write a text file (test inputs) and return its path.
inline std::filesystem::path write_text(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p;
}

// A fresh, empty folder for one test's files: <tmp>/<group>_<pid>/<name>.
inline std::filesystem::path fresh_scratch(const std::string& group, const std::string& name) {
  const auto d =
      std::filesystem::temp_directory_path() / (group + "_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// `armando check` of a case text written to case.yaml in a fresh scratch folder.
inline CommandResult check_case(const std::string& group, const std::string& name,
                                const std::string& text) {
  const std::filesystem::path c = write_text(fresh_scratch(group, name) / "case.yaml", text);
  return run_command(armando_exe() + " check " + c.string());
}

// Start `armando run CASE --output OUT --quiet [extra]` in the background (one thread);
// returns its pid, for tests that signal a live run.
inline pid_t spawn_run(const std::filesystem::path& case_file, const std::filesystem::path& out,
                       const char* extra = nullptr) {
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("OMP_NUM_THREADS", "1", 1);
    const std::string exe = armando_exe();
    execl(exe.c_str(), exe.c_str(), "run", case_file.c_str(), "--output", out.c_str(), "--quiet",
          extra, static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

}  // namespace armando::testing

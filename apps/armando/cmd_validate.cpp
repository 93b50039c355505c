// armando validate [--quick] [--output DIR] [--jobs N] [--suite FILE] [--set KEY=VALUE] [CASE...]
//
// Finds the validation suite (installed: BIN/../share/armando/validation/cases.yaml; from
// the build tree: the source tree's validation/cases.yaml) and hands over to its runner,
// validation/validate.py, which checks the suite, runs the cases with this executable,
// compares them and writes the report. The comparison scripts are Python (numpy,
// matplotlib): the interpreter is $ARMANDO_PYTHON, else the one found at configure time.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "armando/error.hpp"
#include "cli.hpp"
#include "commands.hpp"

#ifndef ARMANDO_SOURCE_DIR
#define ARMANDO_SOURCE_DIR ""
#endif
#ifndef ARMANDO_DEFAULT_PYTHON
#define ARMANDO_DEFAULT_PYTHON "/usr/bin/python3"
#endif

namespace armando::app {

namespace fs = std::filesystem;

namespace {

void validate_usage() {
  std::printf(
      "usage: armando validate [options] [CASE ...]\n"
      "Run the validation suite (every case, or the named ones), compare each run with its\n"
      "reference and write DIR/index.html and DIR/summary.json.\n"
      "  --quick          the reduced-resolution variant of each case (minutes)\n"
      "  --output DIR     report folder (default validation-report/)\n"
      "  --jobs N         cases run N at a time (default 1)\n"
      "  --suite FILE     suite file (default: the installed or source-tree\n"
      "                   validation/cases.yaml)\n"
      "  --set KEY=VALUE  add an override to every run of the suite (repeatable; e.g. to\n"
      "                   see that the suite fails when a model is broken)\n"
      "  --list           list the cases and exit\n"
      "The suite's format: validation/README.md. Environment: ARMANDO_PYTHON (default %s).\n"
      "exit codes: 0 every case passed, 1 a case failed, 2 bad suite or arguments\n",
      ARMANDO_DEFAULT_PYTHON);
}

// The folder that holds validation/cases.yaml: the installation's share/armando beside
// bin/, else the source tree this executable was built from.
fs::path suite_root(const fs::path& exe, std::vector<std::string>& tried) {
  std::error_code ec;
  const fs::path installed = exe.parent_path().parent_path() / "share" / "armando";
  const std::vector<fs::path> candidates = {installed, fs::path(ARMANDO_SOURCE_DIR)};
  for (const auto& root : candidates) {
    if (root.empty()) continue;
    const fs::path suite = root / "validation" / "cases.yaml";
    tried.push_back(suite.string());
    if (fs::is_regular_file(suite, ec)) return root;
  }
  return {};
}

}  // namespace

int cmd_validate(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    validate_usage();
    return exit_ok;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return bad_input("validate: cannot find this executable: " + ec.message());

  std::vector<std::string> tried;
  const fs::path root = suite_root(exe, tried);
  if (root.empty())
    return bad_input("validate: no validation suite found (looked for " + join(tried) +
                     "); install armando or give --suite FILE from a source tree");
  const fs::path runner = root / "validation" / "validate.py";
  if (!fs::is_regular_file(runner, ec))
    return bad_input("validate: the suite runner " + runner.string() + " is missing");

  const char* env_python = std::getenv("ARMANDO_PYTHON");
  const std::string python =
      env_python && *env_python ? std::string(env_python) : std::string(ARMANDO_DEFAULT_PYTHON);
  if (::access(python.c_str(), X_OK) != 0)
    return bad_input("validate: Python interpreter '" + python + "' is not executable (" +
                     std::strerror(errno) +
                     "); set ARMANDO_PYTHON to a python3 that has numpy and matplotlib");

  std::vector<std::string> args = {
      python,   runner.string(), "--armando", exe.string(),
      "--root", root.string(),   "--suite",   (root / "validation" / "cases.yaml").string()};
  // Options after ours win: a --suite given on the command line overrides the default.
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  std::vector<char*> cargs;
  for (auto& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  ::execv(python.c_str(), cargs.data());
  return bad_input("validate: cannot start " + python + ": " + std::strerror(errno));
}

}  // namespace armando::app

// Small helpers shared by the subcommands: argument scanning and error reporting.
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace armando::app {

inline constexpr int exit_ok = 0;
inline constexpr int exit_run_failed = 1;
inline constexpr int exit_bad_input = 2;

// Print "armando: error: <msg>" on stderr and return exit_bad_input.
int bad_input(const std::string& msg);

// True when argv holds -h or --help.
bool wants_help(int argc, char** argv);

// Run a subcommand body, mapping exceptions to exit codes and messages:
// InputError -> 2, RunError -> 1, anything else -> 1 with "internal error".
int guarded(const std::function<int()>& body);

// A JSON string literal: quotes, backslashes and control characters escaped.
std::string json_string(const std::string& s);

// Console logging; the run adds its log file with open_run_log (armando/run_log.hpp).
void setup_logging(bool quiet);

}  // namespace armando::app

// The run's log file (output.log_file in the output folder).
//
// Every line is handed to the kernel with one write(2) as it is logged (no buffer), so a run
// killed at any moment, SIGKILL included, leaves every line logged before it. A write that
// fails (full disk, file-size limit) is remembered: check_run_log() then ends the run with a
// RunError naming the file, as any other output that cannot be written.
#pragma once

#include <filesystem>
#include <string>

namespace armando {

// Add the file to the default logger (every level from debug up). `append` continues an
// existing log (a restart into the same folder); otherwise the file starts empty.
// RunError naming the file when it cannot be opened.
void open_run_log(const std::filesystem::path& file, bool append);

// RunError "cannot write the log '<file>': <reason>" once a log write failed.
void check_run_log();

// A line for the log file only (the terminal has it already, or shows it otherwise).
void log_to_file_only(const std::string& level, const std::string& line);

}  // namespace armando

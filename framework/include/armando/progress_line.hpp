// The run's progress line: step/total, simulated time, dt, elapsed and remaining wall time,
// speed, and what was written at this step. On a terminal it is redrawn in place and cut to
// the terminal's width (no wrapped lines piling up); the log file gets the whole line.
#pragma once

#include <cstddef>
#include <string>

namespace armando {

struct ProgressInfo {
  long step = 0;
  long end_step = -1;  // -1: the run ends at end_time
  double time = 0, end_time = 0, dt = 0;
  double elapsed_s = 0;
  double remaining_s = -1;  // < 0: unknown
  double particle_steps_per_s = 0;
  std::string wrote;  // "snapshot", "checkpoint", "snapshot+checkpoint" or ""
};

// The line, fields dropped from the least useful (speed, dt, elapsed, simulated time) until
// it fits in `width` characters; width 0 = no limit.
std::string progress_text(const ProgressInfo& p, std::size_t width = 0);

// Columns of the terminal on stderr: $COLUMNS when set to a number, else the terminal's
// size (ioctl), else 80.
std::size_t terminal_width();

// "12.3 s", "4 min 05 s", "2 h 03 min".
std::string duration_text(double seconds);

}  // namespace armando

#include "armando/progress_line.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace armando {

std::string duration_text(double s) {
  char b[48];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60)
    std::snprintf(b, sizeof b, "%.1f s", s);
  else if (s < 3600)
    std::snprintf(b, sizeof b, "%d min %02d s", static_cast<int>(s / 60),
                  static_cast<int>(std::fmod(s, 60.0)));
  else
    std::snprintf(b, sizeof b, "%ld h %02d min", static_cast<long>(s / 3600),
                  static_cast<int>(std::fmod(s, 3600.0) / 60));
  return b;
}

std::string progress_text(const ProgressInfo& p, std::size_t width) {
  char b[96];
  // Fields in display order, with the rank at which they are dropped (higher goes first).
  struct Part {
    std::string text;
    int drop;
  };
  std::vector<Part> parts;
  if (p.end_step >= 0)
    std::snprintf(b, sizeof b, "step %ld of %ld", p.step, p.end_step);
  else
    std::snprintf(b, sizeof b, "step %ld", p.step);
  parts.push_back({b, 0});
  if (p.end_step < 0 && p.end_time > 0)
    std::snprintf(b, sizeof b, "t %.4e/%.4e s", p.time, p.end_time);
  else
    std::snprintf(b, sizeof b, "t %.4e s", p.time);
  parts.push_back({b, 3});
  std::snprintf(b, sizeof b, "dt %.3e s", p.dt);
  parts.push_back({b, 5});
  parts.push_back({"elapsed " + duration_text(p.elapsed_s), 4});
  parts.push_back(
      {"ETA " + (p.remaining_s < 0 ? std::string("?") : duration_text(p.remaining_s)), 1});
  if (p.particle_steps_per_s > 0) {
    std::snprintf(b, sizeof b, "%.3g particle-steps/s", p.particle_steps_per_s);
    parts.push_back({b, 6});
  }
  if (!p.wrote.empty()) parts.push_back({"[" + p.wrote + "]", 2});

  for (int limit = 7;; --limit) {
    std::string line;
    for (const auto& part : parts)
      if (part.drop < limit) line += (line.empty() ? "" : "  ") + part.text;
    if (width == 0 || line.size() <= width || limit == 1)
      return width > 0 && line.size() > width ? line.substr(0, width) : line;
  }
}

std::size_t terminal_width() {
  if (const char* c = std::getenv("COLUMNS")) {
    char* end = nullptr;
    const long n = std::strtol(c, &end, 10);
    if (end != c && *end == '\0' && n > 0) return static_cast<std::size_t>(n);
  }
  winsize ws{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
  return 80;
}

}  // namespace armando

// The progress line: every field on a wide terminal, cut to fit a narrow one (the step and
// the remaining time stay longest), the terminal width from $COLUMNS, durations readable.
#include "armando/progress_line.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace {

armando::ProgressInfo sample() {
  armando::ProgressInfo p;
  p.step = 1200;
  p.end_step = 50000;
  p.time = 1.234e-3;
  p.dt = 1.0e-6;
  p.elapsed_s = 75.0;
  p.remaining_s = 3050.0;
  p.particle_steps_per_s = 2.1e6;
  p.wrote = "checkpoint";
  return p;
}

}  // namespace

TEST(ProgressLine, WideLineHasEveryField) {
  const std::string s = armando::progress_text(sample(), 200);
  for (const char* part :
       {"step 1200 of 50000", "t 1.2340e-03 s", "dt 1.000e-06 s", "elapsed 1 min 15 s",
        "ETA 50 min 50 s", "2.1e+06 particle-steps/s", "[checkpoint]"})
    EXPECT_NE(s.find(part), std::string::npos) << part << " in " << s;
  EXPECT_EQ(armando::progress_text(sample(), 0), s);  // 0 = no limit
}

TEST(ProgressLine, NarrowTerminalsGetAShorterLineThatFits) {
  for (std::size_t w : {20u, 35u, 49u, 60u, 80u}) {
    const std::string s = armando::progress_text(sample(), w);
    EXPECT_LE(s.size(), w) << s;
    EXPECT_EQ(s.rfind("step 1200", 0), 0u) << s;
  }
  const std::string s49 = armando::progress_text(sample(), 49);
  EXPECT_NE(s49.find("ETA 50 min 50 s"), std::string::npos) << s49;
  EXPECT_EQ(s49.find("particle-steps"), std::string::npos) << s49;
  EXPECT_LE(armando::progress_text(sample(), 5).size(), 5u);
}

TEST(ProgressLine, TimeEndedRunsShowTheEndTime) {
  armando::ProgressInfo p = sample();
  p.end_step = -1;
  p.end_time = 4e-3;
  p.remaining_s = -1;
  const std::string s = armando::progress_text(p);
  EXPECT_NE(s.find("step 1200  t 1.2340e-03/4.0000e-03 s"), std::string::npos) << s;
  EXPECT_NE(s.find("ETA ?"), std::string::npos) << s;
}

TEST(ProgressLine, WidthFromColumns) {
  setenv("COLUMNS", "57", 1);
  EXPECT_EQ(armando::terminal_width(), 57u);
  setenv("COLUMNS", "wide", 1);
  EXPECT_GT(armando::terminal_width(), 0u);  // the terminal's, or 80
  unsetenv("COLUMNS");
}

TEST(ProgressLine, Durations) {
  EXPECT_EQ(armando::duration_text(12.34), "12.3 s");
  EXPECT_EQ(armando::duration_text(245), "4 min 05 s");
  EXPECT_EQ(armando::duration_text(7380), "2 h 03 min");
  EXPECT_EQ(armando::duration_text(-1), "?");
}

// Setups that used to run without a word, hang, or pass `check` and fail in `run`: the
// memory estimate, positions a double cannot hold, coincident particles, absurd h, no fluid,
// a dt that would take 1e300 steps, regions with undefined materials or missing extents, a
// third component in a 2D case; and a second SIGTERM ending a stuck step at once.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::fresh_scratch;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

// A 2D gas case; `region` is the particles list, `time` the time map.
std::string gas2d(const std::string& region, const std::string& time = "{dt: 0.001, steps: 2}") {
  return "name: guard\ndimension: 2\ntime: " + time + R"(
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
)" + region +
         "terms: [{type: pressure}]\noutput: {writers: []}\n";
}

const std::string kBox = "  - {shape: box, min: [0, 0], max: [1, 1], dx: 0.05, e: 2.5, h: 0.06}\n";

armando::testing::CommandResult cmd(const std::string& verb, const fs::path& d,
                                    const std::string& text, const std::string& extra = "") {
  const fs::path f = write_text(d / "case.yaml", text);
  std::string c = armando_exe();
  c += " " + verb + " " + f.string();
  if (verb == "run") c += " --output " + (d / "out").string() + " --quiet";
  return run_command(c + " " + extra);
}

// Both commands refuse with exit 2 and the same reason.
void expect_refused(const fs::path& d, const std::string& text, const std::string& why) {
  for (const char* verb : {"check", "run"}) {
    fs::remove_all(d / "out");
    const auto r = cmd(verb, d, text);
    EXPECT_EQ(r.exit_code, 2) << verb << ": " << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << verb << ": " << r.err;
  }
}

}  // namespace

TEST(SetupGuard, CheckPrintsTheEstimateAndTheParticleCount) {
  const fs::path d = fresh_scratch("armando_setup_guard", "estimate");
  const auto r = cmd("check", d, gas2d(kBox));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("400 particles)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("estimate before building: 400 particles, about"), std::string::npos)
      << r.out;
}

TEST(SetupGuard, EightBillionParticlesAreRefusedBeforeAllocating) {
  const fs::path d = fresh_scratch("armando_setup_guard", "memory");
  // 2,000^3 = 8e9 particles: about 5 TiB.
  const std::string big = R"(name: big
dimension: 3
time: {dt: 0.001, steps: 1}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: box, min: [0, 0, 0], max: [2, 2, 2], dx: 0.001, e: 2.5}
terms: [{type: pressure}]
)";
  for (const char* verb : {"check", "run"}) {
    const auto r = cmd(verb, d, big);
    EXPECT_EQ(r.exit_code, 2) << verb << ": " << r.err;
    EXPECT_NE(r.err.find("for 8e+09 particles but only"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--no-memory-check"), std::string::npos) << r.err;
  }
  // A count no machine holds is refused even with the override.
  std::string absurd = big;
  absurd.replace(absurd.find("dx: 0.001"), 9, "dx: 1e-9");
  const auto r = cmd("check", d, absurd, "--no-memory-check");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("dx is far too small"), std::string::npos) << r.err;
}

TEST(SetupGuard, MemoryLimitOfTheProcessIsRespected) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer reserves terabytes of shadow address space at start, which any
  // ulimit -v forbids: the binary aborts before main.
  GTEST_SKIP() << "an ASan build cannot start under ulimit -v";
#endif
  const fs::path d = fresh_scratch("armando_setup_guard", "rlimit");
  // 1e6 particles need about 700 MiB; under a 400 MiB address-space limit: refused.
  const std::string text = gas2d("  - {shape: box, min: [0, 0], max: [1, 1], dx: 0.001, e: 2.5}\n");
  const fs::path f = write_text(d / "case.yaml", text);
  const auto r = run_command("ulimit -v 409600; " + armando_exe() + " check " + f.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("of memory are available"), std::string::npos) << r.err;
}

// ARMANDO_NODE_MEMORY declares the machine's memory (what a job may take there): the 400
// particles need about 40 MiB, refused under 10 MiB, run under 1 GiB; a value that is not a
// size is bad input.
TEST(SetupGuard, DeclaredNodeMemoryIsRespected) {
  const fs::path d = fresh_scratch("armando_setup_guard", "node_memory");
  const fs::path f = write_text(d / "case.yaml", gas2d(kBox));
  const std::string check = armando_exe() + " check " + f.string();
  auto r = run_command("ARMANDO_NODE_MEMORY=10M " + check);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("but only 10 MiB of memory are available"), std::string::npos) << r.err;
  r = run_command("ARMANDO_NODE_MEMORY=1G " + check);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_command("ARMANDO_NODE_MEMORY=1Gb " + check);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("ARMANDO_NODE_MEMORY=1Gb: expected a size in bytes"), std::string::npos)
      << r.err;
}

TEST(SetupGuard, PositionsBeyondADoubleAreRefusedNotAHang) {
  const fs::path d = fresh_scratch("armando_setup_guard", "overflow");
  // Two regions at +-1e308 (a few particles each): their span overflows a double.
  const std::string text = R"(name: far
dimension: 1
time: {dt: 0.001, steps: 2}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: box, min: [1e307], max: [1.7e308], dx: 1e308, e: 2.5, h: 0.02}
  - {shape: box, min: [-1.7e308], max: [-1e307], dx: 1e308, e: 2.5, h: 0.02}
terms: [{type: pressure}]
)";
  const fs::path f = write_text(d / "case.yaml", text);
  const auto r = run_command("timeout 60 " + armando_exe() + " run " + f.string() + " --output " +
                             (d / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("more than a double can hold"), std::string::npos) << r.err;
}

TEST(SetupGuard, DegenerateSetupsAreRefusedWithTheReason) {
  const fs::path d = fresh_scratch("armando_setup_guard", "degenerate");
  // The same lattice twice, exclusive: false: every particle sits on another.
  expect_refused(d,
                 gas2d(kBox + "  - {shape: box, min: [0, 0], max: [1, 1], dx: 0.05, e: 2.5, "
                              "h: 0.06, exclusive: false}\n"),
                 "400 particles sit exactly on another particle");
  // A box at x = 1e15 m with dx 0.01: a double resolves 0.125 m there.
  expect_refused(
      d, gas2d("  - {shape: box, min: [1e15, 0], max: [1.0000000000001e15, 1], dx: 0.01}\n"),
      "a double resolves only");
  expect_refused(d, gas2d("  - {shape: box, min: [0, 0], max: [1, 1], dx: 0.05, h: 1e300}\n"),
                 "every particle would see thousands of neighbours");
  expect_refused(d, gas2d("  - {shape: box, min: [0, 0], max: [1, 1], dx: 0.05, h: 1e-300}\n"),
                 "no particle would have a neighbour");
  expect_refused(d, gas2d("  - {shape: box, min: [0, 0], max: [1, 1], dx: 0.05, kind: wall}\n"),
                 "nothing would move");
  expect_refused(d, gas2d(kBox, "{dt: 1e-300, end_time: 1}"), "would take 1e+300 steps");
}

TEST(SetupGuard, OverlappingRegionsThatAddMassAreWarnedAbout) {
  const fs::path d = fresh_scratch("armando_setup_guard", "overlap");
  // A second lattice offset by half a cell inside the first: kept, and said.
  const auto r =
      cmd("check", d,
          gas2d(kBox + "  - {shape: box, min: [0.01, 0.01], max: [0.51, 0.51], dx: 0.05, "
                       "e: 2.5, h: 0.06, exclusive: false}\n"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("particles[1] (box): 100 particles lie inside an earlier region"),
            std::string::npos)
      << r.err;
}

TEST(SetupGuard, CheckRejectsWhatRunRejects) {
  const fs::path d = fresh_scratch("armando_setup_guard", "check_run");
  expect_refused(d,
                 gas2d("  - {shape: box, material: steel, min: [0, 0], max: [1, 1], dx: 0.05}\n"),
                 "case.yaml:7:18: particles[0]: 'material': 'steel' is not defined; materials: "
                 "gas");
  expect_refused(d, gas2d("  - {shape: box, dx: 0.05}\n"), "a box needs min and max");
  expect_refused(d, gas2d("  - {shape: box, min: [0, 0], max: [1, 1], dx: 0.05, v: [1, 2, 3]}\n"),
                 "'v': component 3 is 3 but a 2D case has no z axis");
  // A zero third component is fine (an explicit 2D vector in 3D notation).
  const auto ok = cmd("check", d,
                      gas2d("  - {shape: box, min: [0, 0, 0], max: [1, 1, 0], "
                            "dx: 0.05, v: [1, 2, 0]}\n"));
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(SetupGuard, SecondSignalEndsAStuckStepAtOnce) {
  const fs::path d = fresh_scratch("armando_setup_guard", "signal");
  // h = 100 dx: 40,000 particles with ~25,000 neighbours each, 1e9 pairs, a step of seconds
  // even in one pass a pair (at h = 50 dx the step took under 0.3 s once the pass got
  // faster, and ended before the second signal); the first SIGTERM asks for the end of the
  // step, the second must not wait for it.
  const fs::path f =
      write_text(d / "case.yaml",
                 gas2d("  - {shape: box, min: [0, 0], max: [1, 1], dx: 0.005, e: 2.5, h: 0.5}\n",
                       "{dt: 1e-6, steps: 100000}"));
  const fs::path out = d / "out";
  const std::string script =
      "OMP_NUM_THREADS=1 " + armando_exe() + " run " + f.string() + " --output " + out.string() +
      " & p=$!; for i in $(seq 600); do grep -q 'particles, output in' " + out.string() +
      "/armando.log 2>/dev/null && break; sleep 0.1; done; sleep 0.5; kill -TERM $p; sleep 0.3; "
      "kill -TERM $p; t0=$(date +%s); wait $p; rc=$?; echo rc=$rc waited=$(( $(date +%s) - t0 ))";
  const fs::path sh = write_text(d / "signal.sh", script + "\n");
  const auto r = run_command("sh " + sh.string());
  EXPECT_NE(r.out.find("rc=1 "), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.err.find("second signal: stopping now"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no checkpoint was written"), std::string::npos) << r.err;
}

TEST(SetupGuard, CutRemovesTheHalfSpaceBeyondItsPlane) {
  const fs::path d = fresh_scratch("armando_setup_guard", "cut");
  // A disc of radius 0.5 (dx 0.05: 316 particles) cut at y = 0.3: the segment beyond holds
  // the lattice points with y > 0.3 inside the circle.
  const std::string disc =
      "  - {shape: sphere, centre: [0, 0], radius: 0.5, dx: 0.05, e: 2.5, h: 0.06";
  const auto whole = cmd("check", d, gas2d(disc + "}\n"));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const auto cut = cmd("check", d, gas2d(disc + ", cut_point: [0, 0.3], cut_normal: [0, 2]}\n"));
  ASSERT_EQ(cut.exit_code, 0) << cut.err;
  // Lattice points (cell-centred, y = -0.475 ... 0.475) beyond y = 0.3 inside the circle.
  int beyond = 0;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const double x = -0.475 + 0.05 * i, y = -0.475 + 0.05 * j;
      if (x * x + y * y < 0.25 && y > 0.3) ++beyond;
    }
  auto count = [](const std::string& out) {
    const std::size_t at = out.find(" particles)");
    return std::stoi(out.substr(out.rfind(' ', at - 1) + 1, at));
  };
  EXPECT_GT(beyond, 10);
  EXPECT_EQ(count(whole.out) - count(cut.out), beyond) << whole.out << cut.out;
  const auto half = cmd("check", d, gas2d(disc + ", cut_point: [0, 0.3]}\n"));
  EXPECT_EQ(half.exit_code, 2) << half.err;
  EXPECT_NE(half.err.find("a cut needs both cut_point and cut_normal"), std::string::npos)
      << half.err;
  // Two planes through the centre (x > 0 and y > 0 cut off) leave the quarter x, y < 0: a
  // quarter of the 316 (the lattice is symmetric and has no point on an axis).
  const auto quarter =
      cmd("check", d, gas2d(disc + ", cut_point: [0, 0], cut_normal: [1, 0, 0, 1]}\n"));
  ASSERT_EQ(quarter.exit_code, 0) << quarter.err;
  EXPECT_EQ(4 * count(quarter.out), count(whole.out)) << quarter.out << whole.out;
  const auto odd =
      cmd("check", d, gas2d(disc + ", cut_point: [0, 0], cut_normal: [1, 0, 0, 1, 1]}\n"));
  EXPECT_EQ(odd.exit_code, 2) << odd.err;
  EXPECT_NE(odd.err.find("needs 2 components per plane, got 5"), std::string::npos) << odd.err;
}

// Results must not depend on the thread count: every pair pass is a gather (particle i
// writes only its own rates, summing its neighbours in the order the neighbour search gives,
// which does not depend on threads), so OMP_NUM_THREADS=1 and =2 give the same bits. The
// check runs the armando executable on small cases that exercise continuity and summation
// density, walls, gravity, reordering, the CFL rule and variable h, and compares every
// number of the final CSV snapshot (written in shortest round-trip form): exactly, and to
// 1e-12 relative as the documented minimum.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

// A small 3D dam break: water column against one-layer fixed walls, 20 steps.
const char* kDamBreak = R"(
name: case
dimension: 3
kernel: cubic_spline
nnps: {type: linked_list, reorder_every: 7}
density: continuity
smoothing: constant
integrator: leapfrog
time: {dt: 0, courant: 0.2, steps: 20}
materials:
  water: {eos: polynomial, rho0: 1000.0, a1: 1.0e5}
particles:
  - {shape: box, min: [0.02, 0.02, 0.02], max: [0.105, 0.105, 0.165], dx: 0.02, offset: node, h_factor: 1.7320508}
  - {shape: box, min: [0, 0, 0], max: [0.41, 0.13, 0.01], dx: 0.02, offset: node, h_factor: 1.7320508, kind: wall, exclusive: true}
  - {shape: box, min: [0, 0, 0.02], max: [0.01, 0.13, 0.21], dx: 0.02, offset: node, h_factor: 1.7320508, kind: wall, exclusive: true}
terms:
  - {type: pressure}
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.0}
  - {type: gravity}
boundaries:
  - {type: fixed_particles}
output:
  checkpoint: false
  writers: [{type: csv, every: 20}]
)";

// 2D hot gas patch: summation density, variable h, XSPH, artificial heat.
const char* kBlast = R"(
name: case
dimension: 2
kernel: cubic_spline
nnps: {type: linked_list, reorder_every: 5}
density: summation
smoothing: density
integrator: predictor_corrector
time: {dt: 0, courant: 0.25, steps: 20}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: sphere, centre: [0, 0], radius: 0.1, dx: 0.008, rho: 1.0, e: 1.0,
     heat_peak_e: 20.0, heat_sigma: 0.02, heat_centre: [0, 0], h_factor: 1.3}
terms:
  - {type: pressure}
  - {type: artificial_viscosity}
  - {type: artificial_heat}
  - {type: xsph, epsilon: 0.3}
output:
  checkpoint: false
  writers: [{type: csv, every: 20}]
)";

std::vector<double> numbers(const std::string& csv) {
  std::vector<double> v;
  std::istringstream in(csv.substr(csv.find('\n') + 1));
  std::string cell;
  while (std::getline(in, cell, ',')) {
    std::istringstream line(cell);
    std::string part;
    while (std::getline(line, part)) v.push_back(std::stod(part));
  }
  return v;
}

void expect_thread_independent(const std::string& name, const char* text) {
  const fs::path d =
      fs::temp_directory_path() / ("armando_threads_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  const fs::path c = write_text(d / "case.yaml", text);
  std::string snap[2];
  for (int t = 1; t <= 2; ++t) {
    std::string sub = "t";
    sub += std::to_string(t);
    const fs::path out = d / sub;
    std::string cmd = "OMP_NUM_THREADS=";  // built step by step: GCC 12 -Wrestrict false positive
    cmd += std::to_string(t);
    cmd += ' ';
    cmd += armando_exe();
    cmd += " run ";
    cmd += c.string();
    cmd += " --quiet --output ";
    cmd += out.string();
    const auto r = run_command(cmd);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    snap[t - 1] = read_text(out / "case_000020.csv");
    ASSERT_FALSE(snap[t - 1].empty());
  }
  const auto a = numbers(snap[0]), b = numbers(snap[1]);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 1000u);
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double scale = std::max({std::abs(a[k]), std::abs(b[k]), 1e-300});
    worst = std::max(worst, std::abs(a[k] - b[k]) / scale);
  }
  EXPECT_LE(worst, 1e-12) << name << ": 1 vs 2 threads differ by " << worst << " (relative)";
  EXPECT_EQ(snap[0], snap[1]) << name << ": 1 and 2 threads are not bit for bit equal";
  fs::remove_all(d);
}

TEST(Threads, DamBreakIndependentOfThreadCount) { expect_thread_independent("dam", kDamBreak); }
TEST(Threads, SummationBlastIndependentOfThreadCount) {
  expect_thread_independent("blast", kBlast);
}

}  // namespace

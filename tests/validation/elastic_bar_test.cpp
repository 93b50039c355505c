// Elastic bar through the real binary: a thermal pulse (heated at constant volume) in a 1D,
// laterally confined bar splits into two compression pulses that run at the longitudinal
// speed c_L = sqrt((K + 4G/3)/rho) -- 22 % faster than the bulk sound speed sqrt(K/rho) a
// fluid of the same EOS carries (checked too, so the test tells a solid from a fluid).
// Aluminium-like: rho 2700 kg/m^3, K 70 GPa, G 26 GPa: c_L = 6226 m/s, c_bulk = 5092 m/s.
// The speed is the right pulse's velocity peak (parabola through the three highest points)
// between 1 us and 2.5 us: 9.3 mm = 93 particle spacings of travel. Tolerance 2 % (the
// issue's): the 1D cubic-spline lattice factor at h = 1.4 dx is below 0.1 %
// (configs/thermal_shock_1d.yaml), the pulse strain (3e-5) makes the nonlinear advance
// negligible.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "csv_column.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::column;
using armando::testing::fresh_scratch;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

// Position of the velocity peak at x > 0 (parabolic interpolation).
double peak(const fs::path& csv) {
  const std::string t = read_text(csv);
  const auto x = column(t, "x"), v = column(t, "vx");
  std::size_t k = 0;
  for (std::size_t i = 1; i + 1 < x.size(); ++i)
    if (x[i] > 0 && (k == 0 || v[i] > v[k])) k = i;
  const double y0 = v[k - 1], y1 = v[k], y2 = v[k + 1];
  return x[k] + 0.5 * (x[k + 1] - x[k]) * (y0 - y2) / (y0 - 2 * y1 + y2);
}

const char* ul_terms = "{type: stress}";
// The total-Lagrangian form (plugins/term/total_lagrangian.cpp): same bar, same viscosity.
const char* tl_terms = "{type: total_lagrangian}";

double pulse_speed(const std::string& name, const std::string& integrator,
                   const std::string& strength, const std::string& solid_term = ul_terms) {
  const fs::path d = fresh_scratch("armando_elastic_bar", name);
  const std::string text = R"(
name: bar
dimension: 1
density: continuity
integrator: )" + integrator +
                           R"(
time: {dt: 5.0e-9, steps: 500}
materials:
  al:
    eos: polynomial
    rho0: 2700
    a1: 70.0e9
    b0: 2.0
)" + strength + R"(
particles:
  - {shape: box, min: [-0.025], max: [0.025], dx: 1.0e-4, offset: cell, h_factor: 1.4,
     material: al, heat_peak_e: 1000.0, heat_sigma: 1.0e-3, heat_centre: [0.0]}
terms:
  - )" + solid_term + R"(
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.2}
output:
  checkpoint: false
  writers: [{type: csv, every: 200}]
)";
  const fs::path c = write_text(d / "bar.yaml", text);
  const auto r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                             (d / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return 0;
  const double x1 = peak(d / "out" / "bar_000200.csv");  // 1 us
  const double x2 = peak(d / "out" / "bar_000500.csv");  // 2.5 us (final frame)
  fs::remove_all(d);
  return (x2 - x1) / 1.5e-6;
}

const double c_long = std::sqrt((70e9 + 4.0 / 3.0 * 26e9) / 2700.0);
const double c_bulk = std::sqrt(70e9 / 2700.0);
const char* elastic = "    strength: {type: elastic, shear_modulus: 26.0e9}";

}  // namespace

TEST(ElasticBar, ConfinedPulseRunsAtTheLongitudinalSpeedLeapfrog) {
  const double c = pulse_speed("leapfrog", "leapfrog", elastic);
  std::printf("leapfrog: pulse speed %.1f m/s, c_L %.1f m/s (%+.2f %%)\n", c, c_long,
              100 * (c / c_long - 1));
  EXPECT_NEAR(c, c_long, 0.02 * c_long);
}

TEST(ElasticBar, ConfinedPulseRunsAtTheLongitudinalSpeedPredictorCorrector) {
  const double c = pulse_speed("pc", "predictor_corrector", elastic);
  std::printf("predictor_corrector: pulse speed %.1f m/s, c_L %.1f m/s (%+.2f %%)\n", c, c_long,
              100 * (c / c_long - 1));
  EXPECT_NEAR(c, c_long, 0.02 * c_long);
}

TEST(ElasticBar, WithoutStrengthThePulseRunsAtTheBulkSpeed) {
  const double c = pulse_speed("fluid", "leapfrog", "");
  std::printf("no strength: pulse speed %.1f m/s, c_bulk %.1f m/s (%+.2f %%)\n", c, c_bulk,
              100 * (c / c_bulk - 1));
  EXPECT_NEAR(c, c_bulk, 0.02 * c_bulk);
}

TEST(ElasticBar, TotalLagrangianPulseRunsAtTheLongitudinalSpeed) {
  for (const char* integrator : {"leapfrog", "predictor_corrector"}) {
    const double c = pulse_speed(std::string("tl_") + integrator, integrator, elastic, tl_terms);
    std::printf("total_lagrangian, %s: pulse speed %.1f m/s, c_L %.1f m/s (%+.2f %%)\n", integrator,
                c, c_long, 100 * (c / c_long - 1));
    EXPECT_NEAR(c, c_long, 0.02 * c_long) << integrator;
  }
}

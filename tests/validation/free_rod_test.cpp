// A free thin rod through the real binary: a compression pulse in a 3D rod with free lateral
// surfaces runs at the bar speed c_0 = sqrt(E/rho), 19 % slower than the longitudinal speed
// c_L of the laterally confined bar (elastic_bar_test.cpp), since the rod's sides move out.
// Aluminium-like (the bar test's): rho 2700, K 70 GPa, G 26 GPa, so E = 9KG/(3K + G) =
// 69.4 GPa and c_0 = 5070 m/s (c_L = 6226 m/s).
// Rod: 30 mm long, 0.6 mm square (6 particles across, dx 0.1 mm), pulse from a Gaussian
// heating at constant volume (sigma 1 mm, uniform over the section to 1 %). Its spectrum is
// centred on wavelengths ~ 2 pi sigma = 6 mm, ten times the width: the Rayleigh-Love
// (Pochhammer, first mode) correction c/c_0 = 1 - (nu k r_g)^2/2, r_g^2 = a^2/6 the section's
// radius of gyration, is -0.4 %. The speed is that of the right pulse's peak (section-averaged
// vx, parabola through the three highest slabs) between 0.9 and 2.0 us (5.6 mm of travel); the
// pulse front is then still 2 mm from the free end. Tolerance 2 % (the issue's).
// Six particles across leave most of the section inside a kernel radius of a free surface,
// where the plain SPH sums see a truncated kernel: the plain scheme carries the pulse at
// 4276 m/s (-15.7 %). The Bonet & Lok (1999) correction of the velocity gradient and of the
// stress divergence (stress term: velocity_gradient, correction) makes both consistent there;
// it needs the artificial viscosity alpha 1, beta 2 against the particle modes the corrected
// operators no longer damp (with alpha 0.1 the run blows up at the rod's edges).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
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

// Position of the peak of the section-averaged vx at x > 0 (parabola through three slabs).
double peak(const fs::path& csv) {
  const std::string t = read_text(csv);
  const auto x = column(t, "x"), v = column(t, "vx");
  std::map<long, std::pair<double, int>> slab;  // lattice index -> (sum vx, count)
  for (std::size_t i = 0; i < x.size(); ++i) {
    auto& s = slab[std::lround(x[i] / 1.0e-4 - 0.5)];
    s.first += v[i];
    s.second += 1;
  }
  std::vector<double> xs, vs;
  for (const auto& [k, s] : slab)
    if (k >= 0)
      xs.push_back((static_cast<double>(k) + 0.5) * 1.0e-4), vs.push_back(s.first / s.second);
  std::size_t k = 1;
  for (std::size_t i = 1; i + 1 < xs.size(); ++i)
    if (vs[i] > vs[k]) k = i;
  const double y0 = vs[k - 1], y1 = vs[k], y2 = vs[k + 1];
  return xs[k] + 0.5 * (xs[k + 1] - xs[k]) * (y0 - y2) / (y0 - 2 * y1 + y2);
}

const double E = 9 * 70e9 * 26e9 / (3 * 70e9 + 26e9);
const double c_bar = std::sqrt(E / 2700.0);

}  // namespace

TEST(FreeRod, PulseRunsAtTheBarSpeed) {
  const fs::path d = fresh_scratch("armando_free_rod", "rod");
  const fs::path c = write_text(d / "rod.yaml", R"(
name: rod
dimension: 3
density: continuity
integrator: leapfrog
time: {dt: 4.5e-9, steps: 445}
materials:
  al:
    eos: polynomial
    rho0: 2700
    a1: 70.0e9
    b0: 2.0
    strength: {type: elastic, shear_modulus: 26.0e9}
particles:
  - {shape: box, min: [-0.015, 0, 0], max: [0.015, 6.0e-4, 6.0e-4], dx: 1.0e-4, h_factor: 1.3,
     material: al, heat_peak_e: 1000.0, heat_sigma: 1.0e-3, heat_centre: [0.0, 3.0e-4, 3.0e-4]}
terms:
  - {type: stress, velocity_gradient: bonet_lok, correction: bonet_lok}
  - {type: artificial_viscosity, alpha: 1.0, beta: 2.0}
output:
  checkpoint: false
  writers: [{type: csv, every: 200}]
)");
  // 445 steps: the last frame (2.0 us) is written at the end; frame 200 is 0.9 us.
  const auto r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                             (d / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double x1 = peak(d / "out" / "rod_000200.csv");
  const double x2 = peak(d / "out" / "rod_000445.csv");
  const double speed = (x2 - x1) / (245 * 4.5e-9);
  std::printf("free rod: pulse speed %.1f m/s, c_0 = sqrt(E/rho) %.1f m/s (%+.2f %%)\n", speed,
              c_bar, 100 * (speed / c_bar - 1));
  EXPECT_NEAR(speed, c_bar, 0.02 * c_bar);
  fs::remove_all(d);
}

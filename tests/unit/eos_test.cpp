// Equations of state, loaded by name through the registry: values at hand-computed states,
// continuity across branches, the sound speed against a finite difference of p, the tensile
// clamp, and parameter validation.
#include "armando/eos.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "armando/error.hpp"
#include "armando/plugin_loader.hpp"

namespace {

using armando::Eos;

std::shared_ptr<Eos> make_eos(const std::string& name, const std::string& yaml) {
  armando::Registry& r = armando::global_registry();
  const auto& entry = r.find("eos", name);
  const auto p =
      armando::Params::from_yaml(YAML::Load(yaml), entry.params, "test", "eos '" + name + "'");
  armando::ModelContext ctx;
  ctx.dim = 3;
  return r.create<Eos>(name, p, ctx);
}

double pressure(const Eos& eos, double rho, double e) {
  double p = 0.0, c = 0.0;
  eos.state(rho, e, p, c);
  return p;
}
double sound_speed(const Eos& eos, double rho, double e) {
  double p = 0.0, c = 0.0;
  eos.state(rho, e, p, c);
  return c;
}

// c^2 = (dp/drho)_e + p/rho^2 (dp/de)_rho by central differences of the model's own p.
void expect_sound_speed_matches_derivative(const Eos& eos, double rho, double e,
                                           const std::string& where) {
  const double drho = 1e-6 * rho;
  const double p = pressure(eos, rho, e);
  // p is linear in e for every model here; a step on the scale of p/rho keeps rounding small.
  const double de = 1e-6 * std::max(std::abs(e), std::abs(p) / rho + 1.0);
  const double dp_drho = (pressure(eos, rho + drho, e) - pressure(eos, rho - drho, e)) / (2 * drho);
  const double dp_de = (pressure(eos, rho, e + de) - pressure(eos, rho, e - de)) / (2 * de);
  const double c2 = dp_drho + p / (rho * rho) * dp_de;
  ASSERT_GT(c2, 0.0) << where;
  const double c = sound_speed(eos, rho, e);
  EXPECT_NEAR(c * c, c2, 1e-6 * c2) << where << " rho = " << rho << " e = " << e;
}

std::string message_of_input_error(const std::string& name, const std::string& yaml) {
  try {
    make_eos(name, yaml);
  } catch (const armando::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// ---------------------------------------------------------------------------------------
// ideal_gas

TEST(IdealGasEos, PressureAndPhysicalSoundSpeed) {
  const auto eos = make_eos("ideal_gas", "{gamma: 1.4}");
  // Sod's left state: rho = 1, e = 2.5 -> p = 1, c = sqrt(gamma p / rho).
  EXPECT_NEAR(pressure(*eos, 1.0, 2.5), 1.0, 1e-15);
  EXPECT_NEAR(sound_speed(*eos, 1.0, 2.5), std::sqrt(1.4), 1e-15);
  // Air-like: p = 0.4 * 1.2 * 2.5e5 = 1.2e5 Pa, c = sqrt(1.4 * 0.4 * 2.5e5).
  EXPECT_NEAR(pressure(*eos, 1.2, 2.5e5), 1.2e5, 1e-9);
  EXPECT_NEAR(sound_speed(*eos, 1.2, 2.5e5), std::sqrt(1.4e5), 1e-10);
  EXPECT_DOUBLE_EQ(eos->reference_density(), 1.0);
  EXPECT_EQ(eos->viscosity(), 0.0);
}

// The shift is added, as in the original code and Autodyn (legacy MAT lines carry it so):
// p = (gamma-1) rho e + shift, c^2 = gamma (gamma-1) e + (gamma-1) shift / rho.
TEST(IdealGasEos, PressureShiftIsAddedAndItsSoundSpeed) {
  const auto eos = make_eos("ideal_gas", "{gamma: 1.67, pressure_shift: 1.0e5, rho0: 1.6}");
  const double rho = 1.6, e = 3.0e5;
  // 0.67 * 1.6 * 3e5 + 1e5 = 3.216e5 + 1e5
  EXPECT_NEAR(pressure(*eos, rho, e), 4.216e5, 1e-8);
  EXPECT_NEAR(sound_speed(*eos, rho, e), std::sqrt(1.67 * 0.67 * 3.0e5 + 0.67 * 1.0e5 / 1.6),
              1e-10);
  // At e = 0 the pressure is the shift itself.
  EXPECT_NEAR(pressure(*eos, rho, 0.0), 1.0e5, 1e-10);
  expect_sound_speed_matches_derivative(*eos, rho, e, "shifted ideal gas");
  EXPECT_DOUBLE_EQ(eos->reference_density(), 1.6);
}

TEST(IdealGasEos, SoundSpeedMatchesDerivative) {
  const auto eos = make_eos("ideal_gas", "{gamma: 1.4}");
  for (double rho : {0.125, 1.0, 7.0})
    for (double e : {0.1, 2.5, 1e6}) expect_sound_speed_matches_derivative(*eos, rho, e, "gas");
}

TEST(IdealGasEos, NegativeEnergyGivesZeroSoundSpeed) {
  const auto eos = make_eos("ideal_gas", "{}");
  EXPECT_EQ(sound_speed(*eos, 1.0, -1.0), 0.0);
  EXPECT_NEAR(pressure(*eos, 1.0, -1.0), -0.4, 1e-15);
}

TEST(IdealGasEos, GammaMustExceedOne) {
  EXPECT_NE(message_of_input_error("ideal_gas", "{gamma: 1.0}").find("out of range"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------
// polynomial

const char* water_poly =
    "{rho0: 1000, a1: 2.2e9, a2: 9.54e9, a3: 1.46e10, b0: 0.28, b1: 0.28, t1: 2.0e9, t2: 1.0e8}";

TEST(PolynomialEos, HandComputedStates) {
  const auto eos = make_eos("polynomial", water_poly);
  {  // compression: mu = 0.01
    const double mu = 0.01, e = 1000.0;
    const double expect =
        2.2e9 * mu + 9.54e9 * mu * mu + 1.46e10 * mu * mu * mu + (0.28 + 0.28 * mu) * 1000.0 * e;
    EXPECT_NEAR(pressure(*eos, 1010.0, e), expect, 1e-9 * std::abs(expect));
  }
  {  // tension: mu = -0.01
    const double mu = -0.01, e = 500.0;
    const double expect = 2.0e9 * mu + 1.0e8 * mu * mu + 0.28 * 1000.0 * e;
    EXPECT_NEAR(pressure(*eos, 990.0, e), expect, 1e-9 * std::abs(expect));
  }
  EXPECT_EQ(pressure(*eos, 1000.0, 0.0), 0.0);
}

TEST(PolynomialEos, TensionBranchDefaultsToA1) {
  const auto left_out = make_eos("polynomial", "{rho0: 1000, a1: 2.2e9, b0: 0.5}");
  const double mu = -0.002, e = 300.0;
  EXPECT_NEAR(pressure(*left_out, 998.0, e), 2.2e9 * mu + 0.5 * 1000.0 * e, 1e-6);
  // Zero (the default, written out by `check --print`) means a1 too; any other value is used.
  const auto zero = make_eos("polynomial", "{rho0: 1000, a1: 2.2e9, b0: 0.5, t1: 0}");
  EXPECT_NEAR(pressure(*zero, 998.0, e), 2.2e9 * mu + 0.5 * 1000.0 * e, 1e-6);
  const auto own = make_eos("polynomial", "{rho0: 1000, a1: 2.2e9, b0: 0.5, t1: 1.0e9}");
  EXPECT_NEAR(pressure(*own, 998.0, e), 1.0e9 * mu + 0.5 * 1000.0 * e, 1e-6);
}

TEST(PolynomialEos, ContinuousAtReferenceDensity) {
  const auto eos = make_eos("polynomial", water_poly);
  for (double e : {0.0, 1e3, 1e6}) {
    const double below = pressure(*eos, 1000.0 * (1.0 - 1e-12), e);
    const double above = pressure(*eos, 1000.0 * (1.0 + 1e-12), e);
    EXPECT_NEAR(below, above, 1e-2 + 1e-9 * std::abs(above)) << e;
  }
}

TEST(PolynomialEos, LinearWeaklyCompressibleSoundSpeed) {
  // Dam-break form: a1 = rho0 c0^2, nothing else. At rho0 the sound speed is c0.
  const double rho0 = 1000.0, c0 = 40.0;
  const auto eos = make_eos("polynomial", "{rho0: 1000, a1: 1.6e6}");
  EXPECT_NEAR(sound_speed(*eos, rho0, 0.0), c0, 1e-12);
  EXPECT_NEAR(pressure(*eos, 1010.0, 0.0), 1.6e6 * 0.01, 1e-8);
}

TEST(PolynomialEos, SoundSpeedMatchesDerivative) {
  const auto eos = make_eos("polynomial", water_poly);
  for (double rho : {950.0, 995.0, 1005.0, 1100.0})
    for (double e : {0.0, 1e4, 1e6}) expect_sound_speed_matches_derivative(*eos, rho, e, "poly");
}

// ---------------------------------------------------------------------------------------
// shock (mercury as in the examples of the 2008 report)

const char* mercury =
    "{rho0: 13540, c0: 1490, gamma0: 1.96, s: 2.047, min_pressure: -1.5e5, viscosity: 1.5e-3}";

TEST(ShockEos, HandComputedStates) {
  const auto eos = make_eos("shock", mercury);
  const double rho0 = 13540.0, c0 = 1490.0, g0 = 1.96, s = 2.047;
  for (double eta : {1.1, 1.3, 0.99999}) {
    for (double e : {0.0, 1e4, 2.5e5}) {
      const double rho = eta * rho0, mu = eta - 1.0;
      const double d = 1.0 - (s - 1.0) * mu;
      const double ph = rho0 * c0 * c0 * mu * (1.0 + mu) / (d * d);
      const double eh = 0.5 * ph / rho0 * mu / (1.0 + mu);
      const double gamma = g0 * rho0 / rho;
      const double expect = std::max(ph + gamma * rho * (e - eh), -1.5e5);
      EXPECT_NEAR(pressure(*eos, rho, e), expect, 1e-9 * std::abs(expect) + 1e-6)
          << eta << " " << e;
    }
  }
}

TEST(ShockEos, ReferenceStateAndAccessors) {
  const auto eos = make_eos("shock", mercury);
  EXPECT_NEAR(pressure(*eos, 13540.0, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(sound_speed(*eos, 13540.0, 0.0), 1490.0, 1e-9);
  EXPECT_EQ(eos->reference_density(), 13540.0);
  EXPECT_EQ(eos->min_pressure(), -1.5e5);
  EXPECT_EQ(eos->viscosity(), 1.5e-3);
}

TEST(ShockEos, TensileLimitClampsToMinPressure) {
  const auto eos = make_eos("shock", mercury);
  // A stretch of 0.1 % wants about -3e7 Pa: held at exactly -1.5e5 Pa (not 0, as the old code
  // did), while the sound speed stays that of the stretched liquid.
  double p = 0.0, c = 0.0;
  eos->state(0.999 * 13540.0, 0.0, p, c);
  EXPECT_EQ(p, -1.5e5);
  EXPECT_GT(c, 1400.0);
  EXPECT_LT(c, 1500.0);
  // A milder stretch stays above the limit and is not touched.
  const double mild = pressure(*eos, (1.0 - 1e-6) * 13540.0, 0.0);
  EXPECT_LT(mild, 0.0);
  EXPECT_GT(mild, -1.5e5);
  EXPECT_NEAR(mild, -13540.0 * 1490.0 * 1490.0 * 1e-6, 1e-3 * std::abs(mild));
}

TEST(ShockEos, SoundSpeedMatchesDerivative) {
  const auto eos = make_eos("shock", "{rho0: 13540, c0: 1490, gamma0: 1.96, s: 2.047}");
  for (double eta : {0.9, 0.999, 1.001, 1.2, 1.5})
    for (double e : {0.0, 1e4, 1e6})
      expect_sound_speed_matches_derivative(*eos, eta * 13540.0, e, "shock");
}

TEST(ShockEos, HugoniotSingularityIsARunError) {
  const auto eos = make_eos("shock", mercury);
  const double limit = 13540.0 * 2.047 / 1.047;
  EXPECT_TRUE(std::isfinite(pressure(*eos, 0.999 * limit, 0.0)));
  for (double rho : {limit, 1.01 * limit}) {
    try {
      pressure(*eos, rho, 0.0);
      FAIL() << "no error at " << rho;
    } catch (const armando::RunError& e) {
      EXPECT_NE(std::string(e.what()).find("Hugoniot limit"), std::string::npos) << e.what();
    }
  }
}

TEST(ShockEos, MisspeltOrMissingParameter) {
  const std::string m =
      message_of_input_error("shock", "{rho0: 13540, c0: 1490, gama0: 1.96, s: 2.047}");
  EXPECT_NE(m.find("did you mean 'gamma0'"), std::string::npos) << m;
  const std::string missing = message_of_input_error("shock", "{rho0: 13540, gamma0: 1.96, s: 2}");
  EXPECT_NE(missing.find("needs parameter 'c0'"), std::string::npos) << missing;
}

// ---------------------------------------------------------------------------------------
// puff (graphite-like numbers)

const double g_rho0 = 2250.0, g_a1 = 3.3e10, g_a2 = 2.0e10, g_a3 = 1.0e10, g_g0 = 0.35, g_h0 = 0.6,
             g_es = 5.0e7, g_t1 = 3.0e10, g_t2 = 1.0e9;
const char* graphite =
    "{rho0: 2250, a1: 3.3e10, a2: 2.0e10, a3: 1.0e10, gamma0: 0.35, h0: 0.6, es: 5.0e7, "
    "t1: 3.0e10, t2: 1.0e9}";

// The three branches written out, Gamma = gamma0 rho0 / rho.
double puff_compression(double rho, double e) {
  const double mu = rho / g_rho0 - 1.0, gamma = g_g0 * g_rho0 / rho;
  return (g_a1 * mu + g_a2 * mu * mu + g_a3 * mu * mu * mu) * (1.0 - 0.5 * gamma * mu) +
         gamma * rho * e;
}
double puff_cold(double rho, double e) {
  const double mu = rho / g_rho0 - 1.0, gamma = g_g0 * g_rho0 / rho;
  return (g_t1 * mu + g_t2 * mu * mu) * (1.0 - 0.5 * gamma * mu) + gamma * rho * e;
}
double puff_hot(double rho, double e) {
  const double eta = rho / g_rho0;
  const double n = g_a1 / (g_g0 * g_rho0 * g_es);
  return rho * (g_h0 + (g_g0 - g_h0) * std::sqrt(eta)) *
         (e - g_es * (1.0 - std::exp(n * (eta - 1.0) / (eta * eta))));
}

TEST(PuffEos, HandComputedStatesInEachBranch) {
  const auto eos = make_eos("puff", graphite);
  for (double eta : {1.02, 1.2})
    for (double e : {0.0, 1e5, 8e7}) {
      const double rho = eta * g_rho0, expect = puff_compression(rho, e);
      EXPECT_NEAR(pressure(*eos, rho, e), expect, 1e-9 * std::abs(expect)) << eta << " " << e;
    }
  for (double eta : {0.98, 0.8})
    for (double e : {0.0, 1e6, 4.9e7}) {
      const double rho = eta * g_rho0, expect = puff_cold(rho, e);
      EXPECT_NEAR(pressure(*eos, rho, e), expect, 1e-9 * std::abs(expect)) << eta << " " << e;
    }
  // The hot branch is reached (the original code never got here) and differs from the cold.
  for (double eta : {0.98, 0.8, 0.3})
    for (double e : {5.0e7, 6e7, 2e8}) {
      const double rho = eta * g_rho0, expect = puff_hot(rho, e);
      EXPECT_NEAR(pressure(*eos, rho, e), expect, 1e-9 * std::abs(expect)) << eta << " " << e;
      EXPECT_GT(std::abs(expect - puff_cold(rho, e)), 1e-3 * std::abs(expect)) << eta << " " << e;
    }
  EXPECT_EQ(pressure(*eos, g_rho0, 0.0), 0.0);
}

TEST(PuffEos, ContinuousAcrossReferenceDensity) {
  // Every branch gives gamma0 rho0 e at rho0, below and above the sublimation energy.
  const auto eos = make_eos("puff", graphite);
  for (double e : {0.0, 1e6, 4.99e7, 5.01e7, 3e8}) {
    const double below = pressure(*eos, g_rho0 * (1.0 - 1e-10), e);
    const double above = pressure(*eos, g_rho0 * (1.0 + 1e-10), e);
    EXPECT_NEAR(below, above, 1e-8 * (std::abs(above) + g_a1)) << e;
    EXPECT_NEAR(above, g_g0 * g_rho0 * e, 1e-8 * (std::abs(above) + g_a1)) << e;
  }
}

TEST(PuffEos, JumpAtSublimationEnergyVanishesLinearly) {
  // The published model is discontinuous along e = es in expansion; the jump is
  //   mu (a1 - t1 + rho0 es (3 gamma0 - h0)/2) + O(mu^2),
  // so it vanishes at rho0 (the corner of the three branches).
  const auto eos = make_eos("puff", graphite);
  const double slope = g_a1 - g_t1 + g_rho0 * g_es * (3.0 * g_g0 - g_h0) / 2.0;
  for (double mu : {-1e-4, -1e-6}) {
    const double rho = g_rho0 * (1.0 + mu);
    const double hot = pressure(*eos, rho, g_es);
    const double cold = pressure(*eos, rho, std::nextafter(g_es, 0.0));
    EXPECT_NEAR((hot - cold) / mu, slope, 1e-3 * std::abs(slope) + std::abs(mu) * 1e12) << mu;
  }
}

TEST(PuffEos, SoundSpeedMatchesDerivativeInEachBranch) {
  const auto eos = make_eos("puff", graphite);
  for (double eta : {1.01, 1.3})
    expect_sound_speed_matches_derivative(*eos, eta * g_rho0, 1e5, "c");
  for (double eta : {0.99, 0.9})
    expect_sound_speed_matches_derivative(*eos, eta * g_rho0, 1e6, "cold");
  for (double eta : {0.99, 0.7, 0.2})
    expect_sound_speed_matches_derivative(*eos, eta * g_rho0, 1.5e8, "hot");
}

TEST(PuffEos, TensionDefaultsToA1AndClamps) {
  const auto eos = make_eos(
      "puff", "{rho0: 2250, a1: 3.3e10, gamma0: 0.35, h0: 0.6, es: 5.0e7, min_pressure: -2e8}");
  const double mu = -1e-3, rho = g_rho0 * (1.0 + mu), gamma = g_g0 / (1.0 + mu);
  EXPECT_NEAR(pressure(*eos, rho, 0.0), g_a1 * mu * (1.0 - 0.5 * gamma * mu), 1e-3);
  EXPECT_EQ(pressure(*eos, 0.9 * g_rho0, 0.0), -2e8);
}

TEST(PuffEos, MisspeltParameter) {
  const std::string m =
      message_of_input_error("puff", "{rho0: 2250, a1: 3.3e10, gamma0: 0.35, h0: 0.6, e_s: 5.0e7}");
  EXPECT_NE(m.find("did you mean 'es'"), std::string::npos) << m;
}

// ---------------------------------------------------------------------------------------
// all models

TEST(Eos, ComputeFillsOnlyTheListedParticles) {
  // Many particles (the parallel path), every second one listed: each listed slot gets the
  // single-state answer, the others stay untouched.
  const auto eos = make_eos("shock", mercury);
  const std::size_t n = 20000;
  std::vector<double> rho(n), e(n), p(n, 7.0), c(n, 7.0);
  std::vector<armando::Index> idx;
  for (std::size_t i = 0; i < n; ++i) {
    rho[i] = 13540.0 * (0.995 + 0.02 * static_cast<double>(i) / n);
    e[i] = 10.0 * static_cast<double>(i);
    if (i % 2 == 0) idx.push_back(static_cast<armando::Index>(i));
  }
  eos->compute(idx, rho.data(), e.data(), p.data(), c.data());
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 2 == 0) {
      double p1, c1;
      eos->state(rho[i], e[i], p1, c1);
      ASSERT_EQ(p[i], p1) << i;
      ASSERT_EQ(c[i], c1) << i;
    } else {
      ASSERT_EQ(p[i], 7.0) << i;
      ASSERT_EQ(c[i], 7.0) << i;
    }
  }
}

TEST(Eos, NonPositiveDensityIsARunError) {
  for (auto [name, yaml] :
       std::vector<std::pair<std::string, std::string>>{{"ideal_gas", "{}"},
                                                        {"polynomial", water_poly},
                                                        {"shock", mercury},
                                                        {"puff", graphite}}) {
    const auto eos = make_eos(name, yaml);
    EXPECT_THROW(pressure(*eos, 0.0, 1.0), armando::RunError) << name;
    EXPECT_THROW(pressure(*eos, std::nan(""), 1.0), armando::RunError) << name;
  }
}

// The temperature's reference energy (T = t0 + (e - e_ref(rho))/c_v). Condensed matter: the
// isentrope through (rho0, e = 0), so de_ref/drho = p(rho, e_ref)/rho^2 (reversible work is
// no heat); ideal gas: c_v t0 (T = e/c_v).
double reference_energy(const Eos& eos, double rho, double cv_t0 = 0.0) {
  const armando::Index i = 0;
  double e_ref = -1.0;
  eos.reference_energy(std::span<const armando::Index>(&i, 1), &rho, cv_t0, &e_ref);
  return e_ref;
}

TEST(Eos, ReferenceEnergyIsTheIsentropeThroughRho0) {
  for (auto [name, yaml] : std::vector<std::pair<std::string, std::string>>{
           {"polynomial", water_poly}, {"shock", mercury}, {"puff", graphite}}) {
    const auto eos = make_eos(name, yaml);
    const double rho0 = eos->reference_density();
    EXPECT_EQ(reference_energy(*eos, rho0), 0.0) << name;
    for (double eta : {0.9, 0.98, 1.01, 1.1, 1.3}) {
      const double rho = eta * rho0, d = 1e-5 * rho;
      const double e = reference_energy(*eos, rho);
      const double slope =
          (reference_energy(*eos, rho + d) - reference_energy(*eos, rho - d)) / (2.0 * d);
      double p = 0.0, c = 0.0;
      eos->state(rho, e, p, c);
      // Above the tensile clamp p is the model's own pressure; the isentrope uses that one.
      if (p > eos->min_pressure()) {
        EXPECT_NEAR(slope, p / (rho * rho), 1e-6 * std::abs(p) / (rho * rho)) << name << " " << eta;
      }
      EXPECT_GT(e, 0.0) << name << " " << eta;  // work done on the material either way
    }
  }
}

// For the shock EOS the isentrope and the Hugoniot e_H = c0^2 mu^2 / (2 D^2) touch to second
// order at rho0 (they differ by O(mu^3)): 1 % compression gives 111.0 J/kg, 0.8 K in mercury.
TEST(ShockEos, ReferenceEnergyNearTheHugoniot) {
  const auto eos = make_eos("shock", mercury);
  for (double mu : {-0.01, 0.01, 0.03}) {
    const double d = 1.0 - 1.047 * mu, eh = 0.5 * 1490.0 * 1490.0 * mu * mu / (d * d);
    EXPECT_NEAR(reference_energy(*eos, 13540.0 * (1.0 + mu)), eh, 2.0 * std::abs(mu) * eh) << mu;
  }
}

TEST(IdealGasEos, ReferenceEnergyIsCvT0) {
  const auto eos = make_eos("ideal_gas", "{gamma: 1.4}");
  for (double rho : {0.1, 1.0, 10.0})
    EXPECT_EQ(reference_energy(*eos, rho, 717.0 * 293.15), 717.0 * 293.15);
}

TEST(Eos, AllFourAreRegistered) {
  const auto names = armando::global_registry().names("eos");
  for (const char* n : {"ideal_gas", "polynomial", "shock", "puff"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(Eos, UnknownModelSuggestsNearest) {
  try {
    armando::global_registry().find("eos", "shok");
    FAIL() << "no error";
  } catch (const armando::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'shock'"), std::string::npos) << e.what();
  }
}

}  // namespace

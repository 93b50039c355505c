// Integrators against an exact solution: particles in a harmonic potential a = -w^2 x with
// de/dt = w^2 x v (any smooth rate works), driven through the same
// Driver interface the simulation implements. Both schemes must be second order.
#include "armando/integrator.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "armando/plugin_loader.hpp"

namespace {

class HarmonicDriver final : public armando::Driver {
 public:
  explicit HarmonicDriver(double w) : w_(w) {
    ps_.dim = 1;
    ps_.add_real();
    ps_.x[0][0] = 1.0;
    ps_.v[0][0] = 0.0;
    ps_.rho[0] = 1.0;
    ps_.h[0] = 1.0;
    ps_.m[0] = 1.0;
    rates_.resize(1);
  }
  armando::ParticleSet& particles() override { return ps_; }
  armando::Rates& rates() override { return rates_; }
  void evaluate(double, double) override {
    ++evaluations;
    rates_.a[0][0] = -w_ * w_ * ps_.x[0][0];
    rates_.dedt[0] = w_ * w_ * ps_.x[0][0] * ps_.v[0][0];
    rates_.drhodt[0] = 0.0;
  }
  bool density_from_rate() const override { return false; }
  void update_smoothing(double) override {}
  int evaluations = 0;

 private:
  double w_;
  armando::ParticleSet ps_;
  armando::Rates rates_;
};

// Run a quarter period and return the position error at t = T/4 (exact x = cos(pi/2) = 0):
// there the error is the phase error itself, second order (at a full period it would
// cancel to fourth order).
double period_error(const std::string& name, int steps, int* evals = nullptr) {
  armando::Registry& reg = armando::global_registry();
  const auto& entry = reg.find("integrator", name);
  const armando::Params p = armando::Params::from_yaml(YAML::Node(), entry.params, "", name);
  armando::ModelContext ctx;
  ctx.dim = 1;
  auto integ = reg.create<armando::Integrator>(name, p, ctx);
  const double w = 2 * std::numbers::pi;
  HarmonicDriver d(w);
  integ->register_fields(d.particles());
  const double dt = 0.25 / steps;
  for (int s = 0; s < steps; ++s) integ->step(d, s * dt, dt, s == 0);
  if (evals) *evals = d.evaluations;
  return std::abs(d.particles().x[0][0]);
}

// x'' = -x (w = 1) from x = 1 to t_end = 2 with the step dt(t) = dt0 (1 + 0.5 sin t), the last
// step shortened to land on t_end, as the CFL rule and end_time give; returns |x - cos t_end|.
double varying_step_error(const std::string& name, double dt0) {
  armando::Registry& reg = armando::global_registry();
  const auto& entry = reg.find("integrator", name);
  const armando::Params p = armando::Params::from_yaml(YAML::Node(), entry.params, "", name);
  armando::ModelContext ctx;
  ctx.dim = 1;
  auto integ = reg.create<armando::Integrator>(name, p, ctx);
  HarmonicDriver d(1.0);
  integ->register_fields(d.particles());
  const double t_end = 2.0;
  double t = 0.0;
  for (bool first = true; t_end - t > 1e-12; first = false) {
    const double dt = std::min(dt0 * (1.0 + 0.5 * std::sin(t)), t_end - t);
    integ->step(d, t, dt, first);
    t += dt;
  }
  return std::abs(d.particles().x[0][0] - std::cos(t_end));
}

}  // namespace

// A step that changes from step to step must not cost an order: the error still falls
// fourfold when dt0 halves (a leap-frog that kicks with dt_n instead of (dt_{n-1} + dt_n)/2,
// or predicts with dt_n, falls only twofold).
class VaryingStep : public ::testing::TestWithParam<const char*> {};

TEST_P(VaryingStep, SecondOrder) {
  double prev = varying_step_error(GetParam(), 0.04);
  EXPECT_LT(prev, 1e-3) << GetParam();
  for (double dt0 : {0.02, 0.01, 0.005}) {
    const double err = varying_step_error(GetParam(), dt0);
    std::printf("%s: dt0 %.4g error %.4g ratio %.3f\n", GetParam(), dt0, err, prev / err);
    EXPECT_GE(prev / err, 3.8) << GetParam() << " dt0 " << dt0;
    prev = err;
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, VaryingStep,
                         ::testing::Values("leapfrog", "predictor_corrector"));

class SecondOrder : public ::testing::TestWithParam<const char*> {};

TEST_P(SecondOrder, ErrorFallsFourfoldWhenDtHalves) {
  const double e1 = period_error(GetParam(), 200);
  const double e2 = period_error(GetParam(), 400);
  const double e3 = period_error(GetParam(), 800);
  EXPECT_LT(e1, 2e-2) << GetParam();
  EXPECT_NEAR(e1 / e2, 4.0, 0.6) << GetParam() << " " << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 4.0, 0.6) << GetParam() << " " << e2 << " " << e3;
}

INSTANTIATE_TEST_SUITE_P(Integrators, SecondOrder,
                         ::testing::Values("leapfrog", "predictor_corrector"));

TEST(Integrators, EvaluationsPerStep) {
  int evals = 0;
  period_error("leapfrog", 100, &evals);
  EXPECT_EQ(evals, 100);
  period_error("predictor_corrector", 100, &evals);
  EXPECT_EQ(evals, 200);
}

TEST(Integrators, WallParticlesDoNotMove) {
  armando::Registry& reg = armando::global_registry();
  for (const char* name : {"leapfrog", "predictor_corrector"}) {
    const auto& entry = reg.find("integrator", name);
    auto integ = reg.create<armando::Integrator>(
        name, armando::Params::from_yaml(YAML::Node(), entry.params, "", name), {});
    HarmonicDriver d(1.0);
    d.particles().kind[0] = armando::Kind::wall;
    integ->register_fields(d.particles());
    for (int s = 0; s < 10; ++s) integ->step(d, s * 0.01, 0.01, s == 0);
    EXPECT_EQ(d.particles().x[0][0], 1.0) << name;
    EXPECT_EQ(d.particles().v[0][0], 0.0) << name;
  }
}

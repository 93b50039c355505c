// Smoothing-length updates (plugins/smoothing) through the registry.
#include "armando/smoothing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sph_fixture.hpp"

namespace armando {
namespace {

using testing::make_model;

std::shared_ptr<SmoothingUpdate> update(const std::string& name, int dim,
                                        const std::string& yaml = "{}") {
  return make_model<SmoothingUpdate>(name, yaml, dim);
}

ParticleSet particles(int dim) {
  ParticleSet ps = testing::random_cloud(dim, 50, 3u);
  ps.add_ghost(0);  // ghosts are not real particles: never updated
  ps.h.back() = 0.5;
  return ps;
}

TEST(ConstantSmoothing, LeavesHUnchanged) {
  ParticleSet ps = particles(3);
  const auto h0 = ps.h;
  Rates r;
  r.resize(ps.n_real);
  for (auto& d : r.drhodt) d = 1e6;
  update("constant", 3)->update(ps, r, 1e-3);
  EXPECT_EQ(ps.h, h0);
}

// SLE 1: h = factor (m/rho)^(1/dim), exactly, for every real particle with mass.
TEST(DensitySmoothing, IsTheVolumeFormula) {
  for (int dim : {1, 2, 3}) {
    ParticleSet ps = particles(dim);
    ps.m[7] = 0.0;  // a massless (legacy virtual) particle keeps its h
    const double h7 = ps.h[7];
    Rates r;
    r.resize(ps.n_real);
    update("density", dim, "{factor: 1.4}")->update(ps, r, 1e-3);
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      if (i == 7) continue;
      ASSERT_NEAR(ps.h[i], 1.4 * std::pow(ps.m[i] / ps.rho[i], 1.0 / dim), 1e-15 * ps.h[i]);
    }
    EXPECT_EQ(ps.h[7], h7);
    EXPECT_EQ(ps.h.back(), 0.5);
  }
  // Default factor 1.2: a lattice of spacing dx gets h = 1.2 dx.
  ParticleSet ps = testing::lattice(2, 3, 0.02, 1000.0, 1.0);
  Rates r;
  update("density", 2)->update(ps, r, 0.0);
  for (double h : ps.h) EXPECT_NEAR(h, 1.2 * 0.02, 1e-15);
}

// SLE 2: under a uniform compression rho(t) = rho0 (1 + s t) (drho/dt = rho0 s), stepping
// dh/dt = -(h/(dim rho)) drho/dt must follow h0 (rho/rho0)^(-1/dim). The update is first
// order: the error at T falls by half when dt halves (checked), and is below 1e-3 at the
// finest step.
TEST(RateSmoothing, FollowsRhoToTheMinusOneOverDim) {
  for (int dim : {1, 2, 3}) {
    const double rho0 = 1000.0, s = 2.0, T = 0.5, h0 = 0.013;  // rho doubles by T
    auto run = [&](int steps) {
      ParticleSet ps = testing::lattice(dim, 2, 0.01, rho0, 1.3);
      Rates r;
      r.resize(ps.n_real);
      auto sm = update("rate", dim);
      const double dt = T / steps;
      for (int n = 0; n < steps; ++n) {
        // The simulation calls the update after the step: rho is the new density.
        const double rho = rho0 * (1.0 + s * (n + 1) * dt);
        for (std::size_t i = 0; i < ps.n_real; ++i) ps.rho[i] = rho, r.drhodt[i] = rho0 * s;
        sm->update(ps, r, dt);
      }
      const double exact = h0 * std::pow(1.0 + s * T, -1.0 / dim);
      for (std::size_t i = 1; i < ps.n_real; ++i) EXPECT_EQ(ps.h[i], ps.h[0]);
      return std::abs(ps.h[0] - exact) / exact;
    };
    const double e1 = run(200), e2 = run(400), e3 = run(800);
    EXPECT_LT(e3, 1e-3) << dim << "D";
    EXPECT_NEAR(e1 / e2, 2.0, 0.1) << dim << "D";
    EXPECT_NEAR(e2 / e3, 2.0, 0.1) << dim << "D";
    std::printf("rate %dD: relative errors %.3g %.3g %.3g\n", dim, e1, e2, e3);
  }
}

// A step too large for an explicit update (dt drho/dt / (dim rho) = 10/3: h + dt dh/dt < 0)
// keeps h positive: h exp(-10/3).
TEST(RateSmoothing, KeepsHPositiveForHugeSteps) {
  ParticleSet ps = testing::lattice(3, 2, 0.01, 1000.0, 1.3);
  Rates r;
  r.resize(ps.n_real);
  for (auto& d : r.drhodt) d = 1e4;
  update("rate", 3)->update(ps, r, 1.0);
  for (double h : ps.h) EXPECT_NEAR(h, 0.013 * std::exp(-10.0 / 3.0), 1e-15);
}

}  // namespace
}  // namespace armando

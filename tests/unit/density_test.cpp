// Density schemes (plugins/density) through the registry, on lattices and random clouds.
#include "armando/density.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sph_fixture.hpp"

namespace armando {
namespace {

using testing::all_pairs_blocks;
using testing::CubicSplineKernel;
using testing::depth;
using testing::lattice;
using testing::make_model;

constexpr double rho0 = 1000.0;
constexpr double dx = 0.01;

std::shared_ptr<DensityScheme> scheme(const std::string& name, int dim) {
  return make_model<DensityScheme>(name, "{}", dim);
}

struct Lattice {
  ParticleSet ps;
  KernelTable kt;
  std::vector<NeighbourBlock> blocks;
  std::vector<const Eos*> eos;
  double extent;
  Lattice(int dim, int n, double h_over_dx)
      : ps(lattice(dim, n, dx, rho0, h_over_dx)),
        kt(CubicSplineKernel(dim)),
        blocks(all_pairs_blocks(ps, kt)),
        extent((n - 1) * dx) {}
  StepContext ctx() const { return StepContext{ps, kt, eos, ps.dim, 0.0, 0.0, 0}; }
  // Interior: the whole kernel support (2h) lies inside the lattice.
  bool interior(std::size_t i) const { return depth(ps, i, extent) >= 2.0 * ps.h[i] - 1e-12; }
};

// Summation density reproduces rho0 wherever the support is full, up to the lattice
// quadrature of the kernel's unit integral, s0. Checked two ways: rho = rho0 s0 to 1e-6
// (the kernel table's interpolation error), and |s0 - 1| < 5e-3 (cubic spline, h = 1.2 to
// 1.3 dx: the summation error a user sees).
TEST(SummationDensity, GivesReferenceDensityInTheInterior) {
  const struct {
    int dim, n;
    double h;
  } cases[] = {{3, 11, 1.3}, {2, 21, 1.3}, {1, 41, 1.2}};
  for (const auto& c : cases) {
    Lattice L(c.dim, c.n, c.h);
    const double s0 = testing::lattice_moments(CubicSplineKernel(c.dim), c.h).s0;
    auto s = scheme("summation", c.dim);
    EXPECT_TRUE(s->is_summation());
    const StepContext ctx = L.ctx();
    std::size_t checked = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < L.ps.n_real; ++i) {
      if (!L.interior(i)) continue;
      worst = std::max(worst, std::abs(s->summation(i, L.blocks[i], ctx) / (rho0 * s0) - 1.0));
      ++checked;
    }
    EXPECT_GT(checked, 0u);
    EXPECT_LT(worst, 1e-6) << "dim " << c.dim;
    EXPECT_LT(std::abs(s0 - 1.0), 5e-3) << "dim " << c.dim;
    std::printf("summation %dD h=%.1fdx: rho/rho0 - 1 = %.3g in the interior\n", c.dim, c.h,
                s0 - 1.0);
    // A corner particle misses most of its neighbours: summation sees the free surface.
    EXPECT_LT(s->summation(0, L.blocks[0], ctx), 0.85 * rho0);
  }
}

// The self term is m_i W(0, h_i): an isolated particle has exactly that density.
TEST(SummationDensity, IsolatedParticleHasSelfDensity) {
  Lattice L(3, 1, 1.3);
  auto s = scheme("summation", 3);
  const double expected = L.ps.m[0] / (std::acos(-1.0) * std::pow(1.3 * dx, 3));
  EXPECT_NEAR(s->summation(0, L.blocks[0], L.ctx()), expected, 1e-9 * expected);
}

// Normalised summation is exact for a uniform density on any arrangement and up to the free
// surface: numerator and denominator differ by the factor rho0 term by term.
TEST(NormalizedSummationDensity, UniformDensityExactToTheSurface) {
  for (int dim : {1, 2, 3}) {
    Lattice L(dim, dim == 3 ? 9 : dim == 2 ? 15 : 30, 1.3);
    auto s = scheme("normalized_summation", dim);
    EXPECT_TRUE(s->is_summation());
    const StepContext ctx = L.ctx();
    for (std::size_t i = 0; i < L.ps.n_real; ++i)
      ASSERT_NEAR(s->summation(i, L.blocks[i], ctx) / rho0, 1.0, 1e-12) << "dim " << dim;
  }
  // Random cloud, random masses and smoothing lengths: still exact.
  testing::CloudRanges r;
  r.rho[0] = r.rho[1] = rho0;
  ParticleSet ps = testing::random_cloud(3, 300, 7u, r);
  KernelTable kt{CubicSplineKernel(3)};
  auto blocks = all_pairs_blocks(ps, kt);
  std::vector<const Eos*> eos;
  StepContext ctx{ps, kt, eos, 3, 0.0, 0.0, 0};
  auto s = scheme("normalized_summation", 3);
  for (std::size_t i = 0; i < ps.n_real; ++i)
    ASSERT_NEAR(s->summation(i, blocks[i], ctx) / rho0, 1.0, 1e-12);
}

// Plain summation falls off at the surface where the normalised form does not: the
// normalised result is the plain one divided by the (sub-unity) Shepard sum.
TEST(NormalizedSummationDensity, IsPlainSummationOverShepardSum) {
  Lattice L(2, 12, 1.3);
  for (std::size_t i = 0; i < L.ps.n_real; ++i) L.ps.rho[i] = rho0 * (1.0 + 0.1 * L.ps.x[0][i]);
  const StepContext ctx = L.ctx();
  auto plain = scheme("summation", 2);
  auto norm = scheme("normalized_summation", 2);
  for (std::size_t i : {std::size_t{0}, std::size_t{5}, std::size_t{77}}) {
    double g = 0.0, shepard = L.ps.m[i] / L.ps.rho[i] * L.kt.eval(0.0, L.ps.h[i], g);
    for (std::size_t k = 0; k < L.blocks[i].n; ++k) {
      const Index j = L.blocks[i].j[k];
      shepard += L.ps.m[j] / L.ps.rho[j] * L.blocks[i].w[k];
    }
    const double a = norm->summation(i, L.blocks[i], ctx);
    const double b = plain->summation(i, L.blocks[i], ctx) / shepard;
    EXPECT_NEAR(a, b, 1e-12 * b);
  }
}

// Continuity: a rigid translation changes no density, exactly.
TEST(ContinuityDensity, UniformTranslationGivesZeroRate) {
  for (int dim : {1, 2, 3}) {
    Lattice L(dim, dim == 3 ? 7 : 12, 1.3);
    for (std::size_t i = 0; i < L.ps.n_real; ++i) {
      L.ps.v[0][i] = 3.0;
      if (dim > 1) L.ps.v[1][i] = -1.5;
      if (dim > 2) L.ps.v[2][i] = 0.25;
    }
    auto s = scheme("continuity", dim);
    EXPECT_FALSE(s->is_summation());
    const StepContext ctx = L.ctx();
    for (std::size_t i = 0; i < L.ps.n_real; ++i) ASSERT_EQ(s->rate(i, L.blocks[i], ctx), 0.0);
  }
}

// Continuity: v = A x gives drho/dt = -rho tr(A) in the interior (the off-diagonal part of A
// must drop out), times the lattice first moment s1: to 1e-6 against -rho0 tr(A) s1, and
// |s1 - 1| < 2.5e-2 (cubic spline at h = 1.3 dx: 2.2e-2 in 1D, 1.1e-2 in 2D, 6.5e-3 in 3D).
TEST(ContinuityDensity, LinearVelocityFieldGivesMinusRhoDivV) {
  const double A[3][3] = {{2.0, 0.7, -0.3}, {0.4, -0.5, 1.1}, {-0.8, 0.2, 1.5}};
  for (int dim : {1, 2, 3}) {
    Lattice L(dim, dim == 3 ? 11 : dim == 2 ? 21 : 41, 1.3);
    double trace = 0.0;
    for (int a = 0; a < dim; ++a) trace += A[a][a];
    for (std::size_t i = 0; i < L.ps.n_real; ++i)
      for (int a = 0; a < dim; ++a)
        for (int b = 0; b < dim; ++b) L.ps.v[a][i] += A[a][b] * L.ps.x[b][i];
    L.blocks = all_pairs_blocks(L.ps, L.kt);  // blocks carry v_i - v_j: refill after setting v
    auto s = scheme("continuity", dim);
    const StepContext ctx = L.ctx();
    const double s1 = testing::lattice_moments(CubicSplineKernel(dim), 1.3).s1;
    const double expected = -rho0 * trace * s1;
    double worst = 0.0;
    for (std::size_t i = 0; i < L.ps.n_real; ++i)
      if (L.interior(i)) worst = std::max(worst, std::abs(s->rate(i, L.blocks[i], ctx) - expected));
    EXPECT_LT(worst, 1e-6 * std::abs(expected)) << "dim " << dim;
    EXPECT_LT(std::abs(s1 - 1.0), 2.5e-2) << "dim " << dim;
    std::printf("continuity %dD: (drho/dt) / (-rho div v) - 1 = %.3g in the interior\n", dim,
                s1 - 1.0);
  }
}

// Density diffusion: the pair sums cancel in sum_i (m_i/rho_i) D_i (no volume integral of
// density is made or lost) to rounding, on a random cloud with random rho, c, h, and a wall
// particle (left out of the diffusion); uniform density diffuses nothing.
TEST(ContinuityDensity, DiffusionConservesTheDensityIntegral) {
  for (const char* form : {"molteni", "fourtakas"})
    for (int dim : {2, 3}) {
      testing::CloudRanges r;
      r.rho[0] = 990.0, r.rho[1] = 1010.0;
      ParticleSet ps = testing::random_cloud(dim, 300, 11, r);
      ps.kind[7] = Kind::wall;
      const KernelTable kt{CubicSplineKernel(dim)};
      const auto blocks = all_pairs_blocks(ps, kt);
      std::vector<const Eos*> eos;
      const StepContext ctx{ps, kt, eos, dim, 0.0, 0.0, 0};
      auto plain = scheme("continuity", dim);
      auto diff = make_model<DensityScheme>(
          "continuity", std::string("{diffusion: ") + form + ", delta: 0.1}", dim);
      double total = 0.0, scale = 0.0;
      for (std::size_t i = 0; i < ps.n_real; ++i) {
        const double d = diff->rate(i, blocks[i], ctx) - plain->rate(i, blocks[i], ctx);
        if (i == 7) {
          EXPECT_EQ(d, 0.0) << "walls keep their own density law";
        }
        total += ps.m[i] / ps.rho[i] * d;
        scale += std::abs(ps.m[i] / ps.rho[i] * d);
      }
      EXPECT_GT(scale, 0.0);
      EXPECT_LT(std::abs(total), 1e-13 * scale) << form << " " << dim << "D";
    }
}

TEST(ContinuityDensity, DiffusionOfUniformAndOfHydrostaticDensity) {
  // Uniform rho: Molteni gives nothing, and so does Fourtakas without gravity (with it, a
  // uniform column is not at rest). rho = rho0 (1 + g (H - y)/c^2), hydrostatic to first
  // order: Molteni diffuses it where the lattice ends (its sum is a Laplacian only in the
  // bulk), Fourtakas removes the hydrostatic part pair by pair, everywhere.
  const double c = 20.0, g = 9.81;
  Lattice L(2, 15, 1.3);
  for (std::size_t i = 0; i < L.ps.n_real; ++i) L.ps.c[i] = c;
  const StepContext ctx = L.ctx();
  auto molteni = make_model<DensityScheme>("continuity", "{diffusion: molteni}", 2);
  auto fourtakas = make_model<DensityScheme>("continuity", "{diffusion: fourtakas}", 2);
  auto no_g = make_model<DensityScheme>("continuity", "{diffusion: fourtakas, g: [0, 0, 0]}", 2);
  int nonzero = 0;
  for (std::size_t i = 0; i < L.ps.n_real; ++i) {
    ASSERT_EQ(molteni->rate(i, L.blocks[i], ctx), 0.0);
    ASSERT_EQ(no_g->rate(i, L.blocks[i], ctx), 0.0);
    nonzero += fourtakas->rate(i, L.blocks[i], ctx) != 0.0;
  }
  EXPECT_GT(nonzero, 0) << "a uniform column under gravity diffuses towards hydrostatic";
  for (std::size_t i = 0; i < L.ps.n_real; ++i)
    L.ps.rho[i] = rho0 * (1.0 + g * (L.extent - L.ps.x[1][i]) / (c * c));
  L.blocks = all_pairs_blocks(L.ps, L.kt);
  double worst_m = 0.0, worst_f = 0.0;
  for (std::size_t i = 0; i < L.ps.n_real; ++i) {
    worst_m = std::max(worst_m, std::abs(molteni->rate(i, L.blocks[i], ctx)));
    worst_f = std::max(worst_f, std::abs(fourtakas->rate(i, L.blocks[i], ctx)));
  }
  // Scale: delta h c |grad rho| / h.
  const double scale = 0.1 * L.ps.h[0] * c * rho0 * g / (c * c) / L.ps.h[0];
  std::printf("hydrostatic density: |D| molteni %.3g, fourtakas %.3g kg/m^3/s (scale %.3g)\n",
              worst_m, worst_f, scale);
  EXPECT_GT(worst_m, 0.1 * scale);
  // What Fourtakas leaves is of relative order g H / c^2 = 3.4e-3 (the pair uses rho_ij
  // where this profile has rho0).
  EXPECT_LT(worst_f, 5e-3 * worst_m);
}

}  // namespace
}  // namespace armando

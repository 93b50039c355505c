// Bonet & Lok (1999) kernel gradient correction (armando/kernel_correction.hpp): first-order
// consistency on a perturbed lattice. For a linear field f = a . x + f0, the corrected
// estimate sum_j V_j (f_j - f_i) L_i grad_i W_ij equals a at every particle (surface ones,
// with half their support empty, included) to rounding; the uncorrected one errs by ~1 %
// inside and by tens of percent at the surface.
#include "armando/kernel_correction.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <vector>

#include "sph_fixture.hpp"

namespace armando {
namespace {

using testing::all_pairs_blocks;
using testing::CubicSplineKernel;
using testing::lattice;

TEST(KernelCorrection, FirstOrderConsistentOnAPerturbedLattice) {
  const double a[3] = {1.5, -0.7, 2.2}, f0 = 3.0, dx = 0.01;
  for (int dim : {1, 2, 3}) {
    ParticleSet ps = lattice(dim, dim == 3 ? 8 : dim == 2 ? 14 : 30, dx, 1000.0, 1.3);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx), scale(0.9, 1.1);
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      for (int d = 0; d < dim; ++d) ps.x[d][i] += jitter(rng);
      ps.m[i] *= scale(rng);
      ps.rho[i] *= scale(rng);
    }
    const KernelTable kt{CubicSplineKernel(dim)};
    const auto blocks = all_pairs_blocks(ps, kt);
    auto f = [&](std::size_t i) {
      double s = f0;
      for (int d = 0; d < dim; ++d) s += a[d] * ps.x[d][i];
      return s;
    };
    double worst = 0.0, worst_plain = 0.0, norm = 0.0;
    for (int d = 0; d < dim; ++d) norm += a[d] * a[d];
    norm = std::sqrt(norm);
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      const NeighbourBlock& b = blocks[i];
      const GradientCorrection L = bonet_lok_correction(ps, i, b, dim);
      ASSERT_TRUE(L.applied) << "particle " << i;
      double grad[3] = {0, 0, 0}, plain[3] = {0, 0, 0};
      for (std::size_t k = 0; k < b.n; ++k) {
        const std::size_t j = b.j[k];
        const double w = ps.m[j] / ps.rho[j] * (f(j) - f(i));
        double gx = b.gx[k], gy = b.gy[k], gz = b.gz[k];
        plain[0] += w * gx, plain[1] += w * gy, plain[2] += w * gz;
        L.apply(gx, gy, gz);
        grad[0] += w * gx, grad[1] += w * gy, grad[2] += w * gz;
      }
      for (int d = 0; d < 3; ++d) {
        const double exact = d < dim ? a[d] : 0.0;
        worst = std::max(worst, std::abs(grad[d] - exact));
        worst_plain = std::max(worst_plain, std::abs(plain[d] - exact));
      }
    }
    std::printf("%dD perturbed lattice: |grad f - a| / |a| corrected %.2g, uncorrected %.2g\n", dim,
                worst / norm, worst_plain / norm);
    EXPECT_LT(worst, 1e-10 * norm) << dim << "D";
    EXPECT_GT(worst_plain, 0.1 * norm) << dim << "D: the test must see the uncorrected error";
  }
}

// The pressure term with correction: bonet_lok. With p_j = a . (x_j - x_i) (so p_i = 0) the
// product form gives a_i = -(1/rho_i) L_i sum_j V_j (p_j - p_i) grad W = -a / rho_i exactly,
// at every particle of a perturbed lattice, surface included; uncorrected it does not.
TEST(KernelCorrection, CorrectedPressureForceIsFirstOrderConsistent) {
  const double a[3] = {2.0e3, -1.0e3, 0.5e3}, dx = 0.01;
  for (int dim : {2, 3}) {
    ParticleSet ps = lattice(dim, dim == 3 ? 7 : 12, dx, 1000.0, 1.3);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx), scale(0.9, 1.1);
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      for (int d = 0; d < dim; ++d) ps.x[d][i] += jitter(rng);
      ps.rho[i] *= scale(rng);
    }
    const KernelTable kt{CubicSplineKernel(dim)};
    const auto blocks = all_pairs_blocks(ps, kt);
    std::vector<const Eos*> eos;
    const StepContext ctx{ps, kt, eos, dim, 0.0, 0.0, 0};
    auto corrected =
        testing::make_model<Term>("pressure", "{form: product, correction: bonet_lok}", dim);
    auto plain = testing::make_model<Term>("pressure", "{form: product}", dim);
    double worst = 0.0, worst_plain = 0.0, norm = 0.0;
    for (int d = 0; d < dim; ++d) norm += a[d] * a[d];
    for (std::size_t i = 0; i < ps.n_real; i += 5) {
      for (std::size_t j = 0; j < ps.size(); ++j) {
        ps.p[j] = 0.0;
        for (int d = 0; d < dim; ++d) ps.p[j] += a[d] * (ps.x[d][j] - ps.x[d][i]);
      }
      corrected->begin(ctx);
      plain->begin(ctx);
      ParticleRates rc, rp;
      corrected->accumulate(i, blocks[i], ctx, rc);
      plain->accumulate(i, blocks[i], ctx, rp);
      for (int d = 0; d < dim; ++d) {
        const double exact = -a[d] / ps.rho[i];
        worst = std::max(worst, std::abs(rc.a[d] - exact) * ps.rho[i]);
        worst_plain = std::max(worst_plain, std::abs(rp.a[d] - exact) * ps.rho[i]);
      }
    }
    norm = std::sqrt(norm);
    std::printf("%dD pressure force, |rho a + grad p| / |grad p|: corrected %.2g, plain %.2g\n",
                dim, worst / norm, worst_plain / norm);
    EXPECT_LT(worst, 1e-10 * norm);
    EXPECT_GT(worst_plain, 0.1 * norm);
  }
}

TEST(KernelCorrection, IsolatedParticleKeepsTheIdentity) {
  ParticleSet ps = lattice(2, 1, 0.01, 1000.0, 1.3);
  const KernelTable kt{CubicSplineKernel(2)};
  const auto blocks = all_pairs_blocks(ps, kt);
  const GradientCorrection L = bonet_lok_correction(ps, 0, blocks[0], 2);
  EXPECT_FALSE(L.applied);
  double gx = 1.0, gy = 2.0, gz = 3.0;
  L.apply(gx, gy, gz);
  EXPECT_EQ(gx, 1.0);
  EXPECT_EQ(gy, 2.0);
  EXPECT_EQ(gz, 3.0);
}

}  // namespace
}  // namespace armando

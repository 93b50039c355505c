// The total-Lagrangian solid (`total_lagrangian` term) through the registry, on jittered
// lattices with free surfaces on every side: the patch tests (a uniform deformation gradient
// and a linear velocity field are reproduced exactly at every particle, surfaces included,
// through rho = rho0/det F, drho/dt = -rho tr l and the Jaumann rate of S; a rigid rotation
// leaves rho and S unchanged), momentum and total energy conserved to rounding on a randomly
// deformed, randomly stressed body (with and without hourglass control), and objectivity: a
// rotated deformed body has rotated forces and stress rates and the same heating.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "armando/stress_state.hpp"
#include "sph_fixture.hpp"

namespace armando {
namespace {

using testing::CubicSplineKernel;
using testing::make_model;

constexpr double kG = 1e9;

// Symmetric 3x3 as xx yy zz xy xz yz (strength.hpp's stress_field_names).
constexpr int solid_a(int k) { return k < 3 ? k : k == 5 ? 1 : 0; }
constexpr int solid_b(int k) { return k < 3 ? k : k == 3 ? 1 : 2; }

// A lattice of n^dim particles 1 apart, jittered by up to 0.2, as the reference
// configuration (register_fields takes X0 from x).
struct Body {
  ParticleSet ps;
  KernelTable kt;
  std::shared_ptr<Strength> elastic;
  std::vector<const Strength*> strength;
  std::vector<const Eos*> eos{nullptr};
  std::shared_ptr<Term> term;
  Body(int dim, int n, const std::string& yaml, unsigned seed = 5)
      : ps(testing::lattice(dim, n, 1.0, 1000.0, 1.3)), kt(CubicSplineKernel(dim)) {
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    for (std::size_t i = 0; i < ps.n_real; ++i)
      for (int d = 0; d < dim; ++d) ps.x[d][i] += u(gen);
    add_stress_fields(ps, dim);
    elastic = make_model<Strength>("elastic", "{shear_modulus: 1e9}", dim);
    strength = {elastic.get()};
    term = make_model<Term>("total_lagrangian", yaml, dim);
    term->register_fields(ps);
  }
  const double* X0(std::size_t i) const { return &ps.field("X0").data[3 * i]; }
  double& S(int k, std::size_t i) { return ps.field(stress_field_names[k]).data[i]; }
  // One evaluation as the simulation runs it: set_density, begin, apply.
  Rates rates() {
    StepContext ctx{ps, kt, eos, ps.dim, 0.0, 0.0, 0};
    ctx.strength = &strength;
    term->set_density(ps, ctx);
    term->begin(ctx);
    Rates r;
    r.resize(ps.n_real);
    r.zero();
    for (int k = 0; k < stress_components(ps.dim); ++k)
      r.fields[stress_field_names[k]].assign(ps.n_real, 0.0);
    term->apply(ctx, r);
    return r;
  }
};

// x = A X0 + b, v = B X0 + w: F = A, Fdot = B, l = B A^-1 at every particle.
void deform(Body& b, const double (&A)[3][3], const double (&B)[3][3]) {
  const int dim = b.ps.dim;
  for (std::size_t i = 0; i < b.ps.n_real; ++i) {
    const double* X = b.X0(i);
    for (int a = 0; a < dim; ++a) {
      double x = 0.3 * (a + 1), v = -0.1 * (a + 1);
      for (int c = 0; c < dim; ++c) {
        x += A[a][c] * X[c];
        v += B[a][c] * X[c];
      }
      b.ps.x[a][i] = x;
      b.ps.v[a][i] = v;
    }
  }
}

double det(const double (&A)[3][3]) {
  return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
         A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
         A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
}

void inverse(const double (&A)[3][3], double (&out)[3][3]) {
  const double d = det(A);
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) {
      const int a1 = (c + 1) % 3, a2 = (c + 2) % 3, c1 = (a + 1) % 3, c2 = (a + 2) % 3;
      out[a][c] = (A[a1][c1] * A[a2][c2] - A[a1][c2] * A[a2][c1]) / d;
    }
}

// A uniform deformation and a linear velocity field, the matrices' entries beyond dim the
// identity's (plane strain, uniaxial strain).
void linear_field(int dim, double (&A)[3][3], double (&B)[3][3]) {
  const double a[3][3] = {{1.10, 0.07, -0.04}, {-0.05, 0.93, 0.06}, {0.03, -0.08, 1.04}};
  const double bb[3][3] = {{0.4, -0.2, 0.1}, {0.3, -0.5, 0.2}, {-0.1, 0.25, 0.15}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const bool in = r < dim && c < dim;
      A[r][c] = in ? a[r][c] : (r == c ? 1.0 : 0.0);
      B[r][c] = in ? bb[r][c] : 0.0;
    }
}

TEST(TotalLagrangian, UniformDeformationIsReproducedExactlyEverywhere) {
  for (int dim = 1; dim <= 3; ++dim) {
    Body b(dim, dim == 1 ? 20 : dim == 2 ? 10 : 6, "{hourglass: 10}");
    double A[3][3], B[3][3], Ai[3][3], l[3][3] = {};
    linear_field(dim, A, B);
    inverse(A, Ai);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) l[r][c] += B[r][k] * Ai[k][c];
    deform(b, A, B);
    const Rates r = b.rates();
    const double J = det(A), tr = l[0][0] + l[1][1] + l[2][2];
    double d[3][3];
    for (int x = 0; x < 3; ++x)
      for (int y = 0; y < 3; ++y) d[x][y] = 0.5 * (l[x][y] + l[y][x]) - (x == y ? tr / 3.0 : 0.0);
    for (std::size_t i = 0; i < b.ps.n_real; ++i) {
      const double rho = b.ps.m[i] / (b.ps.field("V0").data[i] * J);
      EXPECT_NEAR(b.ps.rho[i], rho, 1e-12 * rho) << dim << " " << i;
      EXPECT_NEAR(r.drhodt[i], -rho * tr, 1e-9 * rho) << dim << " " << i;
      for (int k = 0; k < stress_components(dim); ++k) {
        const double want = 2.0 * kG * d[solid_a(k)][solid_b(k)];
        EXPECT_NEAR(r.fields.at(stress_field_names[k])[i], want, 1e-9 * kG) << dim << " " << k;
      }
      // S = 0, p = 0: no force, no heating (and no hourglass force for a uniform F).
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.a[a][i], 0.0, 1e-9);
      EXPECT_NEAR(r.dedt[i], 0.0, 1e-9);
    }
  }
}

TEST(TotalLagrangian, RigidRotationChangesNeitherDensityNorStress) {
  for (int dim = 2; dim <= 3; ++dim) {
    Body b(dim, dim == 2 ? 10 : 6, "{}");
    // R about z (2D) or about (1, 2, 2)/3 (3D), the body spinning at omega about the same axis.
    const double th = 0.7, w = 3.0;
    double n[3] = {0, 0, 1};
    if (dim == 3) n[0] = 1.0 / 3, n[1] = 2.0 / 3, n[2] = 2.0 / 3;
    const double c = std::cos(th), s = std::sin(th);
    double R[3][3], W[3][3];
    const double K[3][3] = {{0, -n[2], n[1]}, {n[2], 0, -n[0]}, {-n[1], n[0], 0}};
    for (int x = 0; x < 3; ++x)
      for (int y = 0; y < 3; ++y) {
        double kk = 0;
        for (int q = 0; q < 3; ++q) kk += K[x][q] * K[q][y];
        R[x][y] = (x == y ? 1.0 : 0.0) + s * K[x][y] + (1 - c) * kk;
      }
    // v = W x with W = omega K (R X0): B = W R.
    for (int x = 0; x < 3; ++x)
      for (int y = 0; y < 3; ++y) {
        W[x][y] = 0;
        for (int q = 0; q < 3; ++q) W[x][y] += w * K[x][q] * R[q][y];
      }
    deform(b, R, W);
    const Rates r = b.rates();
    for (std::size_t i = 0; i < b.ps.n_real; ++i) {
      const double rho0 = b.ps.m[i] / b.ps.field("V0").data[i];
      EXPECT_NEAR(b.ps.rho[i], rho0, 1e-12 * rho0);
      EXPECT_NEAR(r.drhodt[i], 0.0, 1e-9 * rho0);
      for (int k = 0; k < stress_components(dim); ++k)
        EXPECT_NEAR(r.fields.at(stress_field_names[k])[i], 0.0, 1e-9 * kG) << dim << " " << k;
    }
  }
}

// A randomly deformed body (displacements up to 0.05 spacings), random velocities, deviators
// and pressures (tension too).
void random_state(Body& b, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int dim = b.ps.dim;
  for (std::size_t i = 0; i < b.ps.n_real; ++i) {
    for (int d = 0; d < dim; ++d) {
      b.ps.x[d][i] += 0.05 * u(gen);
      b.ps.v[d][i] = u(gen);
    }
    for (int k = 0; k < stress_components(dim); ++k) b.S(k, i) = 1e5 * u(gen);
    if (dim == 1) b.S(1, i) = -0.5 * b.S(0, i);
    b.S(2, i) = -(b.S(0, i) + b.S(1, i));  // traceless
    b.ps.p[i] = 1e5 * u(gen);
    b.ps.c[i] = 1000.0 * (1.5 + u(gen));
  }
}

TEST(TotalLagrangian, ConservesMomentumAndTotalEnergy) {
  for (const char* yaml : {"{hourglass: 0}", "{hourglass: 10}", "{hourglass: 50}"})
    for (int dim = 1; dim <= 3; ++dim) {
      Body b(dim, dim == 1 ? 20 : dim == 2 ? 10 : 6, yaml, 17u + static_cast<unsigned>(dim));
      random_state(b, 3u + static_cast<unsigned>(dim));
      const Rates r = b.rates();
      double mom[3] = {0, 0, 0}, energy = 0, scale = 0;
      for (std::size_t i = 0; i < b.ps.n_real; ++i) {
        const double m = b.ps.m[i];
        for (int d = 0; d < 3; ++d) {
          mom[d] += m * r.a[d][i];
          energy += m * b.ps.v[d][i] * r.a[d][i];
          scale += std::abs(m * r.a[d][i]) * (1 + std::abs(b.ps.v[d][i]));
        }
        energy += m * r.dedt[i];
      }
      ASSERT_GT(scale, 0.0);
      for (int d = 0; d < 3; ++d) EXPECT_NEAR(mom[d], 0.0, 1e-12 * scale) << yaml << " " << dim;
      EXPECT_NEAR(energy, 0.0, 1e-12 * scale) << yaml << " " << dim;
    }
}

// The hourglass force acts: with alpha 50 a randomly deformed body's accelerations differ
// from alpha 0 (so the conservation above is not of a zero force).
TEST(TotalLagrangian, HourglassControlActsOnNonUniformDeformation) {
  Body a(2, 10, "{hourglass: 0}", 19u), b(2, 10, "{hourglass: 50}", 19u);
  random_state(a, 5u);
  random_state(b, 5u);
  const Rates ra = a.rates(), rb = b.rates();
  double diff = 0, size = 0;
  for (std::size_t i = 0; i < a.ps.n_real; ++i)
    for (int d = 0; d < 2; ++d) {
      diff += std::abs(ra.a[d][i] - rb.a[d][i]);
      size += std::abs(ra.a[d][i]);
    }
  EXPECT_GT(diff, 0.01 * size);
}

// Rotating a deformed, stressed body (x' = R x, v' = R v, S' = R S R^T) rotates its forces
// and its stress rates and keeps its heating and density rate: P' = R P.
TEST(TotalLagrangian, RotatedBodyHasRotatedForcesAndStressRates) {
  for (int dim = 2; dim <= 3; ++dim) {
    Body a(dim, dim == 2 ? 10 : 6, "{hourglass: 10}", 23u),
        b(dim, dim == 2 ? 10 : 6, "{hourglass: 10}", 23u);
    random_state(a, 9u);
    random_state(b, 9u);
    const double th = 1.1, c = std::cos(th), s = std::sin(th);
    double R[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    if (dim == 3) {  // R_z(th) R_x(0.4)
      const double c2 = std::cos(0.4), s2 = std::sin(0.4);
      const double Rx[3][3] = {{1, 0, 0}, {0, c2, -s2}, {0, s2, c2}};
      double t[3][3] = {};
      for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y)
          for (int q = 0; q < 3; ++q) t[x][y] += R[x][q] * Rx[q][y];
      for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y) R[x][y] = t[x][y];
    }
    auto tensor = [&](Body& body, std::size_t i, double(&T)[3][3]) {
      for (int k = 0; k < 6; ++k) {
        const double v = k < stress_components(dim) ? body.S(k, i) : 0.0;
        T[solid_a(k)][solid_b(k)] = T[solid_b(k)][solid_a(k)] = v;
      }
    };
    for (std::size_t i = 0; i < b.ps.n_real; ++i) {
      double x[3], v[3], S[3][3], Sr[3][3] = {};
      for (int d = 0; d < 3; ++d) x[d] = b.ps.x[d][i], v[d] = b.ps.v[d][i];
      for (int d = 0; d < 3; ++d) {
        b.ps.x[d][i] = b.ps.v[d][i] = 0;
        for (int q = 0; q < 3; ++q) {
          b.ps.x[d][i] += R[d][q] * x[q];
          b.ps.v[d][i] += R[d][q] * v[q];
        }
      }
      tensor(b, i, S);
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q)
          for (int m = 0; m < 3; ++m)
            for (int n = 0; n < 3; ++n) Sr[p][q] += R[p][m] * S[m][n] * R[q][n];
      for (int k = 0; k < stress_components(dim); ++k) b.S(k, i) = Sr[solid_a(k)][solid_b(k)];
    }
    const Rates ra = a.rates(), rb = b.rates();
    double scale = 0, rate_scale = 0;
    for (std::size_t i = 0; i < a.ps.n_real; ++i) {
      for (int d = 0; d < 3; ++d) scale = std::max(scale, std::abs(ra.a[d][i]));
      for (int k = 0; k < stress_components(dim); ++k)
        rate_scale = std::max(rate_scale, std::abs(ra.fields.at(stress_field_names[k])[i]));
    }
    ASSERT_GT(scale, 0.0);
    for (std::size_t i = 0; i < a.ps.n_real; ++i) {
      for (int d = 0; d < 3; ++d) {
        double want = 0;
        for (int q = 0; q < 3; ++q) want += R[d][q] * ra.a[q][i];
        EXPECT_NEAR(rb.a[d][i], want, 1e-9 * scale) << dim << " " << i;
      }
      EXPECT_NEAR(rb.dedt[i], ra.dedt[i], 1e-9 * (1 + std::abs(ra.dedt[i])));
      EXPECT_NEAR(rb.drhodt[i], ra.drhodt[i], 1e-9 * (1 + std::abs(ra.drhodt[i])));
      EXPECT_NEAR(b.ps.rho[i], a.ps.rho[i], 1e-12 * a.ps.rho[i]);
      double dS[3][3] = {}, dSr[3][3] = {};
      for (int k = 0; k < 6; ++k) {
        const double v = k < stress_components(dim) ? ra.fields.at(stress_field_names[k])[i] : 0;
        dS[solid_a(k)][solid_b(k)] = dS[solid_b(k)][solid_a(k)] = v;
      }
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q)
          for (int m = 0; m < 3; ++m)
            for (int n = 0; n < 3; ++n) dSr[p][q] += R[p][m] * dS[m][n] * R[q][n];
      for (int k = 0; k < stress_components(dim); ++k)
        EXPECT_NEAR(rb.fields.at(stress_field_names[k])[i], dSr[solid_a(k)][solid_b(k)],
                    1e-9 * rate_scale)
            << dim << " " << k;
    }
  }
}

}  // namespace
}  // namespace armando

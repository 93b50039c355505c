// Test fixtures for pair-loop models: a cubic-spline kernel, lattices and random clouds of
// particles, all-pairs neighbour blocks, and a small driver that evaluates terms the way the
// simulation does (begin, prepass over every particle, accumulate over real ones, apply).
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "armando/kernel.hpp"
#include "armando/neighbours.hpp"
#include "armando/params.hpp"
#include "armando/particles.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/registry.hpp"
#include "armando/step_context.hpp"
#include "armando/term.hpp"

namespace armando::testing {

// Monaghan & Lattanzio (1985) cubic B-spline, support 2h (a fixture, independent of the
// kernel plugins so these tests only exercise the models they are about).
class CubicSplineKernel final : public Kernel {
 public:
  explicit CubicSplineKernel(int dim) : Kernel(dim) {
    const double pi = std::numbers::pi;
    sigma_ = dim == 1 ? 2.0 / 3.0 : dim == 2 ? 10.0 / (7.0 * pi) : 1.0 / pi;
  }
  double support() const override { return 2.0; }
  double w(double q) const override {
    if (q < 1.0) return sigma_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) return sigma_ * 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
    return 0.0;
  }
  double dw(double q) const override {
    if (q < 1.0) return sigma_ * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) return -sigma_ * 0.75 * (2.0 - q) * (2.0 - q);
    return 0.0;
  }

 private:
  double sigma_;
};

// n^dim particles at x = k dx (k = 0..n-1 per axis), density rho0, mass rho0 dx^dim,
// smoothing length h_over_dx * dx; v = 0, p = 0, e = 0, c = 0, material 0, fluid.
inline ParticleSet lattice(int dim, int n, double dx, double rho0, double h_over_dx) {
  ParticleSet ps;
  ps.dim = dim;
  const int nz = dim >= 3 ? n : 1, ny = dim >= 2 ? n : 1;
  for (int kz = 0; kz < nz; ++kz)
    for (int ky = 0; ky < ny; ++ky)
      for (int kx = 0; kx < n; ++kx) {
        const std::size_t i = ps.add_real();
        ps.x[0][i] = kx * dx;
        ps.x[1][i] = ky * dx;
        ps.x[2][i] = kz * dx;
        ps.rho[i] = rho0;
        ps.m[i] = rho0 * std::pow(dx, dim);
        ps.h[i] = h_over_dx * dx;
        ps.id[i] = i;
      }
  ps.n_real = ps.size();
  return ps;
}

// Particles with random x in [0,1]^dim, v in [-1,1]^dim, and m, rho, p, e, c, h drawn
// uniformly from the given ranges (components beyond dim stay zero).
struct CloudRanges {
  double m[2] = {1.0, 2.0};
  double rho[2] = {800.0, 1200.0};
  double p[2] = {1e4, 1e5};
  double e[2] = {1e3, 2e3};
  double c[2] = {10.0, 20.0};
  double h[2] = {0.12, 0.18};
};
inline ParticleSet random_cloud(int dim, std::size_t n, unsigned seed, const CloudRanges& r = {}) {
  std::mt19937_64 gen(seed);
  auto uni = [&](const double(&lim)[2]) {
    return std::uniform_real_distribution<double>(lim[0], lim[1])(gen);
  };
  ParticleSet ps;
  ps.dim = dim;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = ps.add_real();
    for (int d = 0; d < dim; ++d) {
      ps.x[d][i] = uni({0.0, 1.0});
      ps.v[d][i] = uni({-1.0, 1.0});
    }
    ps.m[i] = uni(r.m);
    ps.rho[i] = uni(r.rho);
    ps.p[i] = uni(r.p);
    ps.e[i] = uni(r.e);
    ps.c[i] = uni(r.c);
    ps.h[i] = uni(r.h);
    ps.id[i] = i;
  }
  ps.n_real = ps.size();
  return ps;
}

// Neighbour blocks of every particle (ghosts included) from all-pairs candidates.
inline std::vector<NeighbourBlock> all_pairs_blocks(const ParticleSet& ps, const KernelTable& kt) {
  std::vector<Index> cand(ps.size());
  for (std::size_t j = 0; j < ps.size(); ++j) cand[j] = static_cast<Index>(j);
  std::vector<NeighbourBlock> blocks(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) fill_block(ps, kt, i, cand, blocks[i]);
  return blocks;
}

// Moments of the kernel over an infinite regular lattice of spacing dx, from the analytic
// kernel. On a lattice SPH sums are quadratures of the continuum integrals, so interior
// particles see
//   s0 = sum_j dx^dim W(r_j, h)                       (continuum: 1; self term included)
//   s1 = -sum_j dx^dim x_j dW/dx (r_j, h)  per axis   (continuum: 1)
// and consistent SPH estimates carry these factors exactly: summation density rho0 s0, a
// gradient or divergence of a linear field s1 times the exact one. Tests compare with the
// factor (to the kernel table's interpolation error) and bound |s - 1| separately.
struct LatticeMoments {
  double s0 = 0.0, s1 = 0.0;
};
inline LatticeMoments lattice_moments(const Kernel& k, double h_over_dx) {
  const int dim = k.dim();
  const int reach = static_cast<int>(std::ceil(k.support() * h_over_dx)) + 1;
  LatticeMoments mom;
  const int ny = dim >= 2 ? reach : 0, nz = dim >= 3 ? reach : 0;
  for (int c = -nz; c <= nz; ++c)
    for (int b = -ny; b <= ny; ++b)
      for (int a = -reach; a <= reach; ++a) {
        const double r = std::sqrt(double(a * a + b * b + c * c));
        mom.s0 += k.W(r, h_over_dx);
        if (r > 0.0) mom.s1 -= a * a / r * k.dWdr(r, h_over_dx);
      }
  return mom;
}

// Distance from particle i to the lattice's outer faces (the smallest over the dim axes).
inline double depth(const ParticleSet& ps, std::size_t i, double extent) {
  double d = 1e300;
  for (int a = 0; a < ps.dim; ++a) d = std::min({d, ps.x[a][i], extent - ps.x[a][i]});
  return d;
}

// A model of category Base created through the registry (the path users take) from YAML.
template <class Base>
std::shared_ptr<Base> make_model(const std::string& name, const std::string& yaml, int dim) {
  Registry& reg = global_registry();
  const auto& entry = reg.find(Base::category, name);
  const std::string what = std::string(Base::category) + " '" + name + "'";
  const Params p = Params::from_yaml(YAML::Load(yaml), entry.params, "test", what);
  ModelContext ctx;
  ctx.dim = dim;
  ctx.registry = &reg;
  return reg.create<Base>(name, p, ctx);
}

// Evaluate `terms` in order as the simulation does; returns the rates of the real particles.
inline Rates evaluate(const std::vector<std::shared_ptr<Term>>& terms, const ParticleSet& ps,
                      const KernelTable& kt, const std::vector<const Eos*>& eos,
                      const std::vector<NeighbourBlock>& blocks) {
  StepContext ctx{ps, kt, eos, ps.dim, 0.0, 0.0, 0};
  for (const auto& t : terms) t->begin(ctx);
  for (const auto& t : terms)
    if (t->needs_prepass())
      for (std::size_t i = 0; i < ps.size(); ++i) t->prepass(i, blocks[i], ctx);
  Rates rates;
  rates.resize(ps.n_real);
  rates.zero();
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    ParticleRates r;
    for (const auto& t : terms)
      if (t->pairwise()) t->accumulate(i, blocks[i], ctx, r);
    for (int d = 0; d < 3; ++d) {
      rates.a[d][i] = r.a[d];
      rates.xsph[d][i] = r.xsph[d];
    }
    rates.dedt[i] = r.dedt;
    rates.drhodt[i] = r.drhodt;
  }
  for (const auto& t : terms) t->apply(ctx, rates);
  return rates;
}

}  // namespace armando::testing

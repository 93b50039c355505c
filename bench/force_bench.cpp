// A pressure + artificial-viscosity pair loop over the neighbour blocks of a 3D mercury
// lattice: the cost of one right-hand-side pass with the search included.
//
//   OMP_NUM_THREADS=1 build/bench/force_bench --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
//
// Two versions of the same physics: the registry's `pressure` and `artificial_viscosity`
// terms (one virtual call per particle and term, as the simulation runs them), and the
// same pair loop written inline here (symmetric form p_i/rho_i^2 + p_j/rho_j^2, Monaghan's
// viscosity alpha = 1, beta = 2), which shows what the plugin boundary costs.
#include <benchmark/benchmark.h>
#include <omp.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "armando/neighbours.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/step_context.hpp"
#include "armando/term.hpp"
#include "cubic_spline_3d.hpp"

namespace {

using armando::Index;
using armando::ParticleSet;

constexpr double kDx = 1e-3;     // lattice spacing [m]
constexpr double kRho0 = 13540;  // mercury [kg/m^3]
constexpr double kC0 = 1490;     // [m/s]

using armando::bench::CubicSpline3;

// Mercury lattice with small random density and velocity perturbations, p from a linear EOS.
ParticleSet mercury_lattice(int side, double h_over_dx) {
  ParticleSet ps;
  ps.dim = 3;
  const auto n = static_cast<std::size_t>(side) * side * side;
  ps.resize(n);
  ps.n_real = n;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t k = 0;
  for (int z = 0; z < side; ++z)
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x, ++k) {
        ps.x[0][k] = x * kDx;
        ps.x[1][k] = y * kDx;
        ps.x[2][k] = z * kDx;
        for (int d = 0; d < 3; ++d) ps.v[d][k] = u(rng);
        ps.rho[k] = kRho0 * (1.0 + 1e-3 * u(rng));
        ps.p[k] = kC0 * kC0 * (ps.rho[k] - kRho0);
        ps.c[k] = kC0;
        ps.m[k] = kRho0 * kDx * kDx * kDx;
        ps.h[k] = h_over_dx * kDx;
      }
  return ps;
}

struct Rates {
  std::vector<double> ax, ay, az, dedt;
};

// Rates of particle i from its block (writes slot i only).
inline void pressure_and_viscosity(const ParticleSet& ps, std::size_t i,
                                   const armando::NeighbourBlock& b, Rates& out) {
  constexpr double alpha = 1.0, beta = 2.0;
  const double pi_rho2 = ps.p[i] / (ps.rho[i] * ps.rho[i]);
  const double vxi = ps.v[0][i], vyi = ps.v[1][i], vzi = ps.v[2][i];
  double ax = 0.0, ay = 0.0, az = 0.0, de = 0.0;
  for (std::size_t k = 0; k < b.n; ++k) {
    const Index j = b.j[k];
    const double vx = vxi - ps.v[0][j], vy = vyi - ps.v[1][j], vz = vzi - ps.v[2][j];
    const double vr = vx * b.dx[k] + vy * b.dy[k] + vz * b.dz[k];
    double visc = 0.0;
    if (vr < 0.0) {
      const double hij = 0.5 * (ps.h[i] + ps.h[j]);
      const double mu = hij * vr / (b.r[k] * b.r[k] + 0.01 * hij * hij);
      const double cij = 0.5 * (ps.c[i] + ps.c[j]);
      const double rhoij = 0.5 * (ps.rho[i] + ps.rho[j]);
      visc = (-alpha * cij * mu + beta * mu * mu) / rhoij;
    }
    const double f = ps.m[j] * (pi_rho2 + ps.p[j] / (ps.rho[j] * ps.rho[j]) + visc);
    ax -= f * b.gx[k];
    ay -= f * b.gy[k];
    az -= f * b.gz[k];
    de += 0.5 * f * (vx * b.gx[k] + vy * b.gy[k] + vz * b.gz[k]);
  }
  out.ax[i] = ax;
  out.ay[i] = ay;
  out.az[i] = az;
  out.dedt[i] = de;
}

std::shared_ptr<armando::NeighbourSearch> make_grid() {
  armando::Registry& r = armando::global_registry();
  const auto& e = r.find("nnps", "linked_list");
  return r.create<armando::NeighbourSearch>(
      "linked_list",
      armando::Params::from_yaml(YAML::Load("{}"), e.params, "bench", "nnps 'linked_list'"),
      armando::ModelContext{});
}

std::shared_ptr<armando::Term> make_term(const std::string& name) {
  armando::Registry& r = armando::global_registry();
  const auto& e = r.find("term", name);
  armando::ModelContext ctx;
  ctx.dim = 3;
  std::string what = "term '";  // built stepwise: GCC 12 warns falsely on "lit" + string
  what += name;
  what += "'";
  return r.create<armando::Term>(
      name, armando::Params::from_yaml(YAML::Load("{}"), e.params, "bench", what), ctx);
}

void report(benchmark::State& state, const ParticleSet& ps, const Rates& rates, long pairs) {
  // Momentum check: the symmetric form conserves it, so the summed force must vanish.
  double fx = 0.0, fmax = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    fx += ps.m[i] * rates.ax[i];
    fmax = std::max(fmax, std::abs(ps.m[i] * rates.ax[i]));
  }
  const double n = double(ps.size());
  state.counters["pairs_per_s"] =
      benchmark::Counter(double(pairs), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["particles_per_s"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["neighbours"] = double(pairs) / n;
  state.counters["net_force_rel"] = std::abs(fx) / (fmax * n);
  state.counters["threads"] = omp_get_max_threads();
}

Rates zero_rates(std::size_t n) {
  Rates rates;
  for (auto* v : {&rates.ax, &rates.ay, &rates.az, &rates.dedt}) v->assign(n, 0.0);
  return rates;
}

// Args: lattice side, 100 h/dx.
void BM_ForcePassInline(benchmark::State& state) {
  const ParticleSet ps = mercury_lattice(int(state.range(0)), state.range(1) / 100.0);
  auto grid = make_grid();
  grid->build(ps, 2.0);
  const CubicSpline3 kernel;
  const armando::KernelTable kt(kernel);
  const long n = long(ps.size());
  Rates rates = zero_rates(ps.size());
  long pairs = 0;
  for (auto _ : state) {
    pairs = 0;
#pragma omp parallel reduction(+ : pairs)
    {
      std::vector<Index> cand;
      armando::NeighbourBlock block;
      cand.reserve(1024);
      block.reserve(512);
#pragma omp for schedule(dynamic, 256)
      for (long i = 0; i < n; ++i) {
        cand.clear();
        grid->candidates(ps, std::size_t(i), cand);
        armando::fill_block(ps, kt, std::size_t(i), cand, block);
        pressure_and_viscosity(ps, std::size_t(i), block, rates);
        pairs += long(block.n);
      }
    }
    benchmark::DoNotOptimize(rates.ax.data());
    benchmark::ClobberMemory();
  }
  report(state, ps, rates, pairs);
}

// The registry's pressure and artificial_viscosity terms with their default parameters.
void BM_ForcePassPlugins(benchmark::State& state) {
  const ParticleSet ps = mercury_lattice(int(state.range(0)), state.range(1) / 100.0);
  auto grid = make_grid();
  grid->build(ps, 2.0);
  const CubicSpline3 kernel;
  const armando::KernelTable kt(kernel);
  const std::vector<std::shared_ptr<armando::Term>> terms = {make_term("pressure"),
                                                             make_term("artificial_viscosity")};
  const std::vector<const armando::Eos*> eos;
  const armando::StepContext ctx{ps, kt, eos, 3, 0.0, 1e-7, 0};
  const long n = long(ps.size());
  Rates rates = zero_rates(ps.size());
  long pairs = 0;
  for (auto _ : state) {
    for (const auto& t : terms) t->begin(ctx);
    pairs = 0;
#pragma omp parallel reduction(+ : pairs)
    {
      std::vector<Index> cand;
      armando::NeighbourBlock block;
      cand.reserve(1024);
      block.reserve(512);
#pragma omp for schedule(dynamic, 256)
      for (long i = 0; i < n; ++i) {
        cand.clear();
        grid->candidates(ps, std::size_t(i), cand);
        armando::fill_block(ps, kt, std::size_t(i), cand, block);
        armando::ParticleRates r;
        for (const auto& t : terms) t->accumulate(std::size_t(i), block, ctx, r);
        rates.ax[std::size_t(i)] = r.a[0];
        rates.ay[std::size_t(i)] = r.a[1];
        rates.az[std::size_t(i)] = r.a[2];
        rates.dedt[std::size_t(i)] = r.dedt;
        pairs += long(block.n);
      }
    }
    benchmark::DoNotOptimize(rates.ax.data());
    benchmark::ClobberMemory();
  }
  report(state, ps, rates, pairs);
}

BENCHMARK(BM_ForcePassInline)
    ->ArgNames({"side", "h100"})
    ->ArgsProduct({{46}, {120, 201}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_ForcePassPlugins)
    ->ArgNames({"side", "h100"})
    ->ArgsProduct({{46}, {120, 201}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();

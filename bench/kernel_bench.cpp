// Kernel evaluation: the analytic form through the Kernel interface (a virtual call and
// std::pow per evaluation) against the KernelTable the pair loops use.
//
//   build/bench/kernel_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Uses the registry's kernel/cubic_spline when that plugin is built, else a local cubic
// spline of the same form, so the bench runs before the kernel plugins exist.
#include <benchmark/benchmark.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "armando/kernel.hpp"
#include "armando/plugin_loader.hpp"
#include "cubic_spline_3d.hpp"

namespace {

using armando::bench::CubicSpline3;

std::shared_ptr<armando::Kernel> cubic_spline() {
  armando::Registry& r = armando::global_registry();
  if (r.has("kernel", "cubic_spline")) {
    const auto& e = r.find("kernel", "cubic_spline");
    const auto p =
        armando::Params::from_yaml(YAML::Load("{}"), e.params, "bench", "kernel 'cubic_spline'");
    armando::ModelContext ctx;
    ctx.dim = 3;
    return r.create<armando::Kernel>("cubic_spline", p, ctx);
  }
  return std::make_shared<CubicSpline3>();
}

constexpr std::size_t kSamples = 4096;
constexpr double kH = 1.2e-3;  // [m]

// Distances spread over the support, in a fixed random order (no branch-predictor help).
std::vector<double> distances(double kappa) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, kappa * kH);
  std::vector<double> r(kSamples);
  for (double& x : r) x = u(rng);
  return r;
}

void BM_KernelAnalytic(benchmark::State& state) {
  const auto k = cubic_spline();
  const std::vector<double> r = distances(k->support());
  const armando::Kernel& kr = *k;
  for (auto _ : state) {
    double sum = 0.0;
    for (double x : r) sum += kr.W(x, kH) + kr.dWdr(x, kH);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations() * kSamples));
}

void BM_KernelTable(benchmark::State& state) {
  const auto k = cubic_spline();
  const armando::KernelTable kt(*k);
  const std::vector<double> r = distances(k->support());
  for (auto _ : state) {
    double sum = 0.0;
    for (double x : r) {
      double g = 0.0;
      sum += kt.eval(x, kH, g) + g;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<long>(state.iterations() * kSamples));
}

// Largest deviation of the table from the analytic kernel over the samples, relative to
// W(0) and to max |dW/dr|: what the speed costs in accuracy.
void BM_KernelTableError(benchmark::State& state) {
  const auto k = cubic_spline();
  const armando::KernelTable kt(*k);
  const std::vector<double> r = distances(k->support());
  double ew = 0.0, eg = 0.0, gmax = 0.0;
  for (auto _ : state) {
    ew = eg = gmax = 0.0;
    for (double x : r) {
      double g = 0.0;
      const double w = kt.eval(x, kH, g);
      const double ga = k->dWdr(x, kH);
      ew = std::max(ew, std::abs(w - k->W(x, kH)));
      eg = std::max(eg, std::abs(g * x - ga));  // grad factor * r = dW/dr
      gmax = std::max(gmax, std::abs(ga));
    }
    benchmark::DoNotOptimize(ew);
  }
  state.counters["max_rel_err_W"] = ew / k->W(0.0, kH);
  state.counters["max_rel_err_dW"] = eg / gmax;
}

BENCHMARK(BM_KernelAnalytic);
BENCHMARK(BM_KernelTable);
BENCHMARK(BM_KernelTableError)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();

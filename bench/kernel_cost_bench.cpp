// Cost per pair of each registered kernel (3D), two ways:
//   BM_KernelShapes/<kernel>: KernelTable::shapes() over 4096 random q in [0, support), the
//     kernel alone (its batch form, or the table for a kernel without one);
//   BM_KernelPass/<kernel>: the streamed neighbour pass of a run (grid range filter,
//     distances, kernel values and gradients) over a 46^3 lattice, with h chosen so that
//     every kernel's support radius is 2.4 dx: the same ~57 neighbours, so the pair cost
//     differs only by the kernel.
//
//   OMP_NUM_THREADS=1 build/bench/kernel_cost_bench --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <yaml-cpp/yaml.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "armando/kernel.hpp"
#include "armando/neighbours.hpp"
#include "armando/plugin_loader.hpp"

namespace {

using armando::Kernel;

std::shared_ptr<Kernel> make_kernel(const std::string& name) {
  armando::Registry& r = armando::global_registry();
  const auto& e = r.find("kernel", name);
  const auto p = armando::Params::from_yaml(YAML::Load("{}"), e.params, "bench", name);
  armando::ModelContext ctx;
  ctx.dim = 3;
  return r.create<Kernel>(name, p, ctx);
}

void BM_KernelShapes(benchmark::State& state, const std::string& name) {
  const auto k = make_kernel(name);
  const armando::KernelTable kt(*k);
  constexpr std::size_t n = 4096;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, k->support());
  std::vector<double> q(n), w(n), gq(n);
  for (double& x : q) x = u(rng);
  for (auto _ : state) {
    kt.shapes(q.data(), w.data(), gq.data(), n);
    benchmark::DoNotOptimize(w.data());
    benchmark::DoNotOptimize(gq.data());
  }
  state.counters["ns_per_pair"] = benchmark::Counter(
      double(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_KernelPass(benchmark::State& state, const std::string& name) {
  const auto k = make_kernel(name);
  const armando::KernelTable kt(*k);
  constexpr int side = 46;
  constexpr double dx = 1e-3;
  armando::ParticleSet ps;
  ps.dim = 3;
  const std::size_t n = std::size_t(side) * side * side;
  ps.resize(n);
  ps.n_real = n;
  std::size_t i = 0;
  for (int z = 0; z < side; ++z)
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x, ++i) {
        ps.x[0][i] = x * dx, ps.x[1][i] = y * dx, ps.x[2][i] = z * dx;
        ps.h[i] = 2.4 * dx / k->support();
        ps.m[i] = 1.0;
        ps.id[i] = i;
      }
  armando::Registry& r = armando::global_registry();
  const auto& e = r.find("nnps", "linked_list");
  const auto p = armando::Params::from_yaml(YAML::Load("{}"), e.params, "bench", "linked_list");
  auto grid = r.create<armando::NeighbourSearch>("linked_list", p, armando::ModelContext{});
  grid->build(ps, k->support());
  armando::NeighbourScratch scratch;
  armando::NeighbourBlock block;
  block.reserve(512);
  long pairs = 0;
  for (auto _ : state) {
    pairs = 0;
    grid->prepare(ps);
    for (std::size_t a = 0; a < n; ++a) {
      grid->neighbours(ps, kt, a, scratch, block);
      pairs += long(block.n);
    }
    benchmark::DoNotOptimize(pairs);
  }
  state.counters["neighbours"] = double(pairs) / double(n);
  state.counters["ns_per_pair"] = benchmark::Counter(
      double(pairs), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

// One benchmark per kernel the plugins register (so a new kernel is measured too).
int main(int argc, char** argv) {
  for (const std::string& name : armando::global_registry().names("kernel")) {
    benchmark::RegisterBenchmark(("BM_KernelShapes/" + name).c_str(), BM_KernelShapes, name);
    benchmark::RegisterBenchmark(("BM_KernelPass/" + name).c_str(), BM_KernelPass, name)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

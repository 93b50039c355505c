// Neighbour search micro-benchmarks on 3D lattices: grid build time, and one full pass of
// neighbour blocks over every particle with OpenMP (pairs/s), through candidates() +
// fill_block() or through the grid's streamed neighbours(), for one to three cells per
// support and for particles in lattice, shuffled or cell (locality_order) order.
// Times and rates are per process CPU second (all threads): on a shared machine that is
// steadier than wall time; the wall time column is printed beside it.
//
//   OMP_NUM_THREADS=1 build/bench/nnps_bench --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <omp.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "armando/neighbours.hpp"
#include "armando/plugin_loader.hpp"
#include "cubic_spline_3d.hpp"

namespace {

using armando::Index;
using armando::NeighbourSearch;
using armando::ParticleSet;

constexpr double kDx = 1e-3;  // lattice spacing [m]
constexpr double kKappa = 2.0;

using armando::bench::CubicSpline3;

// side^3 lattice, h = h_over_dx * dx, x fastest. order: 0 as built, 1 shuffled.
ParticleSet lattice(int side, double h_over_dx, int order) {
  ParticleSet ps;
  ps.dim = 3;
  const auto n = static_cast<std::size_t>(side) * side * side;
  ps.resize(n);
  ps.n_real = n;
  std::size_t k = 0;
  for (int z = 0; z < side; ++z)
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x, ++k) {
        ps.x[0][k] = x * kDx;
        ps.x[1][k] = y * kDx;
        ps.x[2][k] = z * kDx;
        ps.h[k] = h_over_dx * kDx;
        ps.m[k] = 1.0;
        ps.id[k] = k;
      }
  if (order == 1) {
    std::vector<Index> perm(n);
    std::iota(perm.begin(), perm.end(), Index(0));
    std::shuffle(perm.begin(), perm.end(), std::mt19937_64(42));
    ps.permute(perm);
  }
  return ps;
}

std::shared_ptr<NeighbourSearch> make_grid(int cells_per_support) {
  armando::Registry& r = armando::global_registry();
  const auto& e = r.find("nnps", "linked_list");
  const auto p = armando::Params::from_yaml(
      YAML::Load("{cells_per_support: " + std::to_string(cells_per_support) + "}"), e.params,
      "bench", "nnps 'linked_list'");
  return r.create<NeighbourSearch>("linked_list", p, armando::ModelContext{});
}

// Args: lattice side, 100 h/dx, cells per support.
void BM_GridBuild(benchmark::State& state) {
  const ParticleSet ps = lattice(int(state.range(0)), state.range(1) / 100.0, 0);
  auto grid = make_grid(int(state.range(2)));
  const auto before = mallinfo2().uordblks;
  grid->build(ps, kKappa);
  const auto after = mallinfo2().uordblks;
  for (auto _ : state) {
    grid->build(ps, kKappa);
    benchmark::ClobberMemory();
  }
  state.counters["particles"] = double(ps.size());
  state.counters["particles_per_s"] =
      benchmark::Counter(double(ps.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["bytes_per_particle"] = double(after - before) / double(ps.size());
  state.counters["threads"] = omp_get_max_threads();
}

// Args: lattice side, 100 h/dx, cells per support, order (0 lattice, 1 shuffled,
// 2 shuffled then sorted by locality_order()), path (0: candidates() + fill_block(), the
// generic route; 1: the grid's own neighbours() after prepare(), the route runs take).
void BM_NeighbourPass(benchmark::State& state) {
  const int order = int(state.range(3));
  const bool streamed = state.range(4) == 1;
  ParticleSet ps = lattice(int(state.range(0)), state.range(1) / 100.0, order == 0 ? 0 : 1);
  auto grid = make_grid(int(state.range(2)));
  grid->build(ps, kKappa);
  if (order == 2) {
    ps.permute(grid->locality_order(ps));
    grid->build(ps, kKappa);
  }
  const CubicSpline3 kernel;
  const armando::KernelTable kt(kernel);
  const long n = long(ps.size());
  long pairs = 0, cands = 0;
  for (auto _ : state) {
    pairs = cands = 0;
    if (streamed) grid->prepare(ps);
#pragma omp parallel reduction(+ : pairs, cands)
    {
      armando::NeighbourScratch scratch;
      armando::NeighbourBlock block;
      scratch.cand.reserve(1024);
      block.reserve(512);
#pragma omp for schedule(dynamic, 256)
      for (long i = 0; i < n; ++i) {
        if (streamed) {
          grid->neighbours(ps, kt, std::size_t(i), scratch, block);
        } else {
          scratch.cand.clear();
          grid->candidates(ps, std::size_t(i), scratch.cand);
          armando::fill_block(ps, kt, std::size_t(i), scratch.cand, block);
          cands += long(scratch.cand.size());
        }
        pairs += long(block.n);
      }
    }
    benchmark::DoNotOptimize(pairs);
  }
  state.counters["pairs_per_s"] =
      benchmark::Counter(double(pairs), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["neighbours"] = double(pairs) / double(n);
  if (!streamed) state.counters["cand_per_nb"] = double(cands) / double(pairs);
  state.counters["threads"] = omp_get_max_threads();
}

// candidates() alone (no distance check): the grid's own share of a pass.
// Args: lattice side, 100 h/dx, cells per support.
void BM_CandidatesOnly(benchmark::State& state) {
  const ParticleSet ps = lattice(int(state.range(0)), state.range(1) / 100.0, 0);
  auto grid = make_grid(int(state.range(2)));
  grid->build(ps, kKappa);
  const long n = long(ps.size());
  long cands = 0;
  for (auto _ : state) {
    cands = 0;
#pragma omp parallel reduction(+ : cands)
    {
      std::vector<Index> cand;
      cand.reserve(1024);
#pragma omp for schedule(dynamic, 256)
      for (long i = 0; i < n; ++i) {
        cand.clear();
        grid->candidates(ps, std::size_t(i), cand);
        cands += long(cand.size());
      }
    }
    benchmark::DoNotOptimize(cands);
  }
  state.counters["cands_per_s"] =
      benchmark::Counter(double(cands), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["threads"] = omp_get_max_threads();
}

// 46^3 = 97k and 100^3 = 1M particles; h = 1.2 dx (~57 neighbours) and 2.01 dx (~270).
BENCHMARK(BM_GridBuild)
    ->ArgNames({"side", "h100", "cps"})
    ->ArgsProduct({{46, 100}, {120, 201}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_NeighbourPass)
    ->ArgNames({"side", "h100", "cps", "order", "path"})
    ->ArgsProduct({{46}, {120, 201}, {1, 2, 3}, {0}, {0, 1}})
    ->Args({46, 201, 2, 1, 1})
    ->Args({46, 201, 2, 2, 1})
    ->Args({100, 120, 2, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_CandidatesOnly)
    ->ArgNames({"side", "h100", "cps"})
    ->ArgsProduct({{46}, {120, 201}, {1, 2, 3}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();

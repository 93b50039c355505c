// Output speed: one 600,000-particle snapshot (the size of the 2008 mercury curtain) through
// the writer plugins and the checkpoint writer, fsync and rename included.
// Target: an HDF5 snapshot in under 1 s.
#include <benchmark/benchmark.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "armando/io/checkpoint.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/writer.hpp"

namespace fs = std::filesystem;
using namespace armando;

namespace {

constexpr std::size_t kParticles = 600000;

const ParticleSet& curtain() {
  static const ParticleSet ps = [] {
    ParticleSet s;
    s.add_field("temperature", 1, "K");
    s.resize(kParticles);
    s.n_real = kParticles;
    for (std::size_t i = 0; i < kParticles; ++i) {
      const double d = static_cast<double>(i);
      for (int k = 0; k < 3; ++k) {
        s.x[k][i] = 1e-3 * d * (k + 1);
        s.v[k][i] = 1e-2 * d;
      }
      s.rho[i] = 13540 + 1e-3 * d;
      s.p[i] = 1e5 + d;
      s.e[i] = 1e3;
      s.c[i] = 1490;
      s.m[i] = 1e-6;
      s.h[i] = 1e-3;
      s.material[i] = static_cast<int>(i % 2);
      s.id[i] = i;
      s.field("temperature").data[i] = 300 + 1e-4 * d;
    }
    return s;
  }();
  return ps;
}

fs::path bench_dir() {
  static const fs::path d = [] {
    auto p = fs::temp_directory_path() / ("armando-io-bench-" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

void write_snapshots(benchmark::State& state, const std::string& writer, const std::string& yaml) {
  Registry& r = global_registry();
  const auto& e = r.find("writer", writer);
  auto w = r.create<Writer>(
      writer, Params::from_yaml(YAML::Load(yaml), e.params, "bench", "writer"), ModelContext{});
  RunInfo info;
  info.output_dir = bench_dir() / writer;
  info.case_name = "curtain";
  fs::create_directories(info.output_dir);
  w->open(info);
  const ParticleSet& ps = curtain();
  long step = 0;
  for (auto _ : state) w->write(Frame{ps, step++, 1e-6 * static_cast<double>(step)});
  w->close();
  state.counters["particles/s"] = benchmark::Counter(static_cast<double>(kParticles),
                                                     benchmark::Counter::kIsIterationInvariantRate);
  fs::remove_all(info.output_dir);
}

void BM_Hdf5Snapshot600k(benchmark::State& s) { write_snapshots(s, "hdf5", "{}"); }
void BM_EnsightBinarySnapshot600k(benchmark::State& s) {
  write_snapshots(s, "ensight", "{format: binary}");
}
void BM_Checkpoint600k(benchmark::State& state) {
  const ParticleSet& ps = curtain();
  CheckpointState st;
  for (auto _ : state) write_checkpoint(bench_dir() / "checkpoint.h5", ps, st);
  fs::remove(bench_dir() / "checkpoint.h5");
}

BENCHMARK(BM_Hdf5Snapshot600k)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(BM_EnsightBinarySnapshot600k)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5);
BENCHMARK(BM_Checkpoint600k)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace

BENCHMARK_MAIN();

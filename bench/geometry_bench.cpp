// Spraying benchmarks: the 3D mercury curtain block of the 2008 report, 4 x 8 x 8 cm at
// dx = 0.755 mm (595,508 particles), from a 12-tetrahedron box mesh; and reading a Nastran
// deck.
#include <benchmark/benchmark.h>

#include <string>

#include "armando/geometry/nastran_reader.hpp"
#include "armando/geometry/spray.hpp"

namespace {

using namespace armando::geometry;

// Box [0,a]x[0,b]x[0,c] [m] as 12 tetrahedra around its centre, written as a free-field deck.
std::string box_deck(double a, double b, double c) {
  std::string t;
  for (int k = 0; k < 8; ++k)
    t += "GRID," + std::to_string(k + 1) + ",," + std::to_string(k & 1 ? a : 0) + "," +
         std::to_string(k & 2 ? b : 0) + "," + std::to_string(k & 4 ? c : 0) + "\n";
  t += "GRID,9,," + std::to_string(a / 2) + "," + std::to_string(b / 2) + "," +
       std::to_string(c / 2) + "\n";
  const int faces[6][4] = {{1, 3, 7, 5}, {2, 6, 8, 4}, {1, 5, 6, 2},
                           {3, 4, 8, 7}, {1, 2, 4, 3}, {5, 7, 8, 6}};
  int e = 1;
  for (const auto& f : faces)
    for (int half = 0; half < 2; ++half)
      t += "CTETRA," + std::to_string(e++) + ",1," + std::to_string(f[0]) + "," +
           std::to_string(f[1 + half]) + "," + std::to_string(f[2 + half]) + ",9\n";
  return t + "ENDDATA\n";
}

void BM_SprayCurtainBlock(benchmark::State& state) {
  const Mesh mesh = parse_nastran(box_deck(0.04, 0.08, 0.08), "curtain.bdf");
  SprayOptions o;
  o.dx = 0.755e-3;  // [m]
  o.rho0 = 13540;   // mercury [kg/m^3]
  o.surfaces.all = state.range(0) != 0;
  std::size_t n = 0;
  for (auto _ : state) {
    const SprayResult r = spray(mesh, o);
    n = r.stats.particles;
    benchmark::DoNotOptimize(r.particles.x[0].data());
  }
  state.counters["particles"] = static_cast<double>(n);
  state.counters["particles/s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SprayCurtainBlock)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadNastranDeck(benchmark::State& state) {
  // 60^3 GRID cards in small field (the reader's per-line cost).
  std::string deck;
  char line[96];
  int id = 1;
  for (int k = 0; k < 60; ++k)
    for (int j = 0; j < 60; ++j)
      for (int i = 0; i < 60; ++i) {
        std::snprintf(line, sizeof line, "GRID    %-8d0       %-8.5g%-8.5g%-8.5g\n", id++, i * 0.1,
                      j * 0.1, k * 0.1);
        deck += line;
      }
  deck += "CTETRA  1       1       1       2       61      3601\nENDDATA\n";
  for (auto _ : state) benchmark::DoNotOptimize(parse_nastran(deck, "grid.bdf").nodes.data());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * deck.size()));
}
BENCHMARK(BM_ReadNastranDeck)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

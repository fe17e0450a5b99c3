// Terrain micro-benchmarks: a FootholdMap look-up, and sampling a 10 m × 10 m
// terrain at 2 cm (250 000 cells) from a .bt file into a FootholdMap.
// Run: footfall_microbench --benchmark_filter=Foothold --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <random>
#include <vector>

#include "footfall/model/foothold_map.hpp"
#include "footfall/model/rng.hpp"
#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/terrain.hpp"

namespace footfall {
namespace {

terrain::GeneratorOptions ten_by_ten() {
  terrain::GeneratorOptions o;
  o.kind = terrain::TerrainKind::kRough;
  o.difficulty = 0.5;
  o.length_m = 10.0;
  o.width_m = 10.0;
  o.cell_m = 0.02;
  return o;
}

/// Random look-ups over a 10 m × 10 m map: the cell and its height.
void BM_FootholdQuery(benchmark::State& state) {
  const FootholdMap map = FootholdMap::from_heights(terrain::generate_heights(ten_by_ten()));
  Rng rng(3);
  std::vector<Eigen::Vector2d> q(4096);
  for (auto& p : q) p = {rng.uniform01() * 10.0, rng.uniform01() * 10.0 - 5.0};
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector2d& p = q[i++ & 4095];
    const FootholdCell* c = map.at(p.x(), p.y());
    benchmark::DoNotOptimize(c != nullptr && c->valid() ? c->height_m : 0.0F);
  }
  state.counters["bytes_per_cell"] = static_cast<double>(sizeof(FootholdCell));
  state.counters["cells"] = static_cast<double>(map.cells().size());
}
BENCHMARK(BM_FootholdQuery);

/// Load a 10 m × 10 m, 2 cm .bt and sample it into a FootholdMap (one thread).
void BM_FootholdSampleFromBt(benchmark::State& state) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "footfall-bench-10x10.bt").string();
  terrain::Terrain::from_heights(terrain::generate_heights(ten_by_ten())).save(path);
  std::size_t cells = 0;
  for (auto _ : state) {
    const terrain::Terrain t = terrain::Terrain::load(path);
    const FootholdMap map = t.sample();
    cells = map.cells().size();
    benchmark::DoNotOptimize(map.valid_fraction());
  }
  state.counters["cells"] = static_cast<double>(cells);
  std::error_code ec;
  std::filesystem::remove(path, ec);
}
BENCHMARK(BM_FootholdSampleFromBt)->Unit(benchmark::kMillisecond)->Iterations(3);

/// Sampling alone (the octree already in memory), and building the map from heights.
void BM_FootholdSampleInMemory(benchmark::State& state) {
  const terrain::Terrain t =
      terrain::Terrain::from_heights(terrain::generate_heights(ten_by_ten()));
  for (auto _ : state) benchmark::DoNotOptimize(t.sample().valid_fraction());
}
BENCHMARK(BM_FootholdSampleInMemory)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_FootholdFromHeights(benchmark::State& state) {
  const HeightGrid g = terrain::generate_heights(ten_by_ten());
  for (auto _ : state) benchmark::DoNotOptimize(FootholdMap::from_heights(g).valid_fraction());
}
BENCHMARK(BM_FootholdFromHeights)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace footfall

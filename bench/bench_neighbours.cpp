// Neighbour search on the L-box leg's fill at the default resolution (63,580 particles,
// 5.88 mm, lattice jittered by +-0.1 r0, seeded): grid build plus pair lists, the step's
// first phase (about a fifth of an L-box step).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "sim/NeighbourGrid.h"

using namespace sccmix::sim;

static void BM_FindNeighboursLBoxFill(benchmark::State& state) {
  const double r0 = 0.1 / 17;
  const int nx = 17, ny = 34, nz = 110;
  std::vector<Vec3> x;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) x.push_back(r0 * Vec3(i + 0.5 + jitter(rng), j + 0.5 + jitter(rng), k + 0.5 + jitter(rng)));
  const Kernel_CubicSpline kernel(1.3 * r0);
  NeighbourGrid grid;
  NeighbourLists lists;
  const Domain domain;
  const int n = static_cast<int>(x.size());
  for (auto _ : state) {
    grid.build(x, kernel.support(), domain);
    grid.findNeighbours(x, n, n, kernel, lists);
    benchmark::DoNotOptimize(lists.pairs.data());
  }
  state.counters["pairs"] = static_cast<double>(lists.totalPairs());
}
BENCHMARK(BM_FindNeighboursLBoxFill)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

BENCHMARK_MAIN();

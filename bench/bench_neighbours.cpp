// Neighbour search on the L-box leg's fill at the default resolution (17 x 34 x 110 = 63,580
// particles, 5.88 mm, lattice jittered by +-0.1 r0, seeded): grid build plus pair lists, the
// first phase of a step (SolverStats::kWallsAndNeighbours).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "sim/NeighbourGrid.h"

using namespace sccmix::sim;

namespace {
constexpr double kLegWidth_m = 0.1;           // the leg's width across x, 17 spacings
constexpr int kNx = 17, kNy = 34, kNz = 110;  // particles along each axis
constexpr double kJitterSpacings = 0.1;       // lattice jitter, in spacings
constexpr double kHOverSpacing = 1.3;         // SolverParams::h_over_spacing
constexpr double kMinTime_s = 3.0;            // the benchmark's shortest run
}  // namespace

static void BM_FindNeighboursLBoxFill(benchmark::State& state) {
  const double r0 = kLegWidth_m / kNx;
  std::vector<Vec3> x;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-kJitterSpacings, kJitterSpacings);
  for (int i = 0; i < kNx; ++i)
    for (int j = 0; j < kNy; ++j)
      for (int k = 0; k < kNz; ++k)
        x.push_back(r0 * Vec3(i + 0.5 + jitter(rng), j + 0.5 + jitter(rng), k + 0.5 + jitter(rng)));
  const Kernel_CubicSpline kernel(kHOverSpacing * r0);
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
BENCHMARK(BM_FindNeighboursLBoxFill)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(kMinTime_s);

BENCHMARK_MAIN();

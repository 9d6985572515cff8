// Cell-list neighbour search equals brute force (open and periodic domains).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "sim/NeighbourGrid.h"

using namespace sccmix::sim;

namespace {
/// Bound of a pair's stored r_ab against the double displacement, m (float pair data).
constexpr double kDisplacementTolerance_m = 1e-6;
/// Fewest neighbours per query point on average (a meaningful number).
constexpr std::size_t kMinMeanNeighbours = 10;

void compare(const Domain& dom, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Vec3> x;
  for (int i = 0; i < 2500; ++i) x.emplace_back(0.1 * U(rng), 0.1 * U(rng), 0.1 * U(rng));
  Kernel_CubicSpline k(0.008);
  const int nQuery = 1800, nFluid = 2000;  // the last 500 act as wall dummies
  NeighbourGrid grid;
  grid.build(x, k.support(), dom);
  NeighbourLists nl;
  nl.stride = 8;  // forces the overflow/regrow path
  grid.findNeighbours(x, nQuery, nFluid, k, nl);
  const auto ref = bruteForceNeighbours(x, nQuery, k.support(), dom);
  std::size_t total = 0;
  for (int a = 0; a < nQuery; ++a) {
    std::vector<int> got;
    const Pair* p = nl.begin(a);
    for (int q = 0; q < nl.count[static_cast<std::size_t>(a)]; ++q) {
      got.push_back(p[q].j);
      if (q < nl.countFluid[static_cast<std::size_t>(a)]) {
        EXPECT_LT(p[q].j, nFluid);
      } else {
        EXPECT_GE(p[q].j, nFluid);
      }
      const Vec3 d =
          dom.minimumImage(x[static_cast<std::size_t>(p[q].j)] - x[static_cast<std::size_t>(a)]);
      EXPECT_NEAR(p[q].rx, d.x(), kDisplacementTolerance_m);
    }
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, ref[static_cast<std::size_t>(a)]) << "particle " << a;
    total += got.size();
  }
  EXPECT_GT(total, kMinMeanNeighbours * static_cast<std::size_t>(nQuery));
}
}  // namespace

TEST(Neighbours, EqualBruteForceOpenDomain) {
  compare(Domain{}, 1);
}

TEST(Neighbours, EqualBruteForcePeriodic) {
  Domain dom;
  dom.periodic[0] = dom.periodic[2] = true;
  dom.lo = Vec3(0, 0, 0);
  dom.hi = Vec3(0.1, 0.1, 0.1);
  compare(dom, 2);
}

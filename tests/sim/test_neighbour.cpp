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
  grid.findNeighbours(x, nQuery, nFluid, k, nl);
  EXPECT_TRUE(nl.recounted);  // no last counts: a counting pass first
  ASSERT_EQ(nl.start.size(), static_cast<std::size_t>(nQuery) + 1);
  EXPECT_EQ(nl.pairs.size(), nl.entries());
  EXPECT_EQ(nl.j.size(), nl.entries());
  EXPECT_EQ(nl.F.size(), nl.entries());
  // again, into rows laid out from these counts: one pass, the same lists
  const std::vector<int> j0 = [&] {
    std::vector<int> all;
    for (int a = 0; a < nQuery; ++a)
      for (int q = 0; q < nl.count[static_cast<std::size_t>(a)]; ++q) all.push_back(nl.index(a)[q]);
    return all;
  }();
  auto sameLists = [&] {
    std::size_t e = 0;
    for (int a = 0; a < nQuery; ++a)
      for (int q = 0; q < nl.count[static_cast<std::size_t>(a)]; ++q)
        if (e >= j0.size() || nl.index(a)[q] != j0[e++]) return false;
    return e == j0.size();
  };
  grid.findNeighbours(x, nQuery, nFluid, k, nl);
  EXPECT_FALSE(nl.recounted);
  EXPECT_TRUE(sameLists());
  EXPECT_EQ(nl.movedRows, 0);
  // last counts too short for some rows (particles that gained neighbours): those rows move
  for (std::size_t a = 0; a < nl.count.size(); a += 3) nl.count[a] = 0;
  grid.findNeighbours(x, nQuery, nFluid, k, nl);
  EXPECT_FALSE(nl.recounted);
  EXPECT_GT(nl.movedRows, 0);
  EXPECT_TRUE(sameLists());
  const auto ref = bruteForceNeighbours(x, nQuery, k.support(), dom);
  std::size_t total = 0;
  for (int a = 0; a < nQuery; ++a) {
    std::vector<int> got;
    const NeighbourRow row = nl.row(a);
    const int* jn = nl.index(a);
    EXPECT_LE(nl.start[static_cast<std::size_t>(a)] +
                  static_cast<std::size_t>(nl.count[static_cast<std::size_t>(a)]),
              nl.entries());
    for (int q = 0; q < nl.count[static_cast<std::size_t>(a)]; ++q) {
      got.push_back(jn[q]);
      if (q < nl.countFluid[static_cast<std::size_t>(a)]) {
        EXPECT_LT(jn[q], nFluid);
      } else {
        EXPECT_GE(jn[q], nFluid);
      }
      const Vec3 d =
          dom.minimumImage(x[static_cast<std::size_t>(jn[q])] - x[static_cast<std::size_t>(a)]);
      EXPECT_NEAR(row.r(q).x(), d.x(), kDisplacementTolerance_m);
      EXPECT_NEAR(row.r(q).z(), d.z(), kDisplacementTolerance_m);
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

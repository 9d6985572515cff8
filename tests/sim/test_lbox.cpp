// The L-box scene (EN 12350-10) at a coarse resolution, and its gate.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/Wall_Gate.h"
#include "sim/measure/FlowFront.h"
#include "sim/scenes/LBoxScene.h"

using namespace sccmix::sim;

TEST(Gate, ClosedThenLiftedAtItsSpeedThenOpen) {
  Wall_Gate gate(0.1, 0.0, 0.2, 0.7, 0.15, 0.01, 3, 0.5, 0.0);
  gate.advance(-0.01);
  EXPECT_NEAR(gate.signedDistance(Vec3(0.09, 0.1, 0.05)), 0.01,
              1e-12);  // closed: a wall beside the leg
  EXPECT_NEAR(gate.normal(Vec3(0.09, 0.1, 0.05)).x(), -1.0, 1e-12);
  gate.advance(0.1);  // lifted 50 mm at 0.5 m/s
  EXPECT_NEAR(gate.bottomZ(), 0.05, 1e-12);
  EXPECT_NEAR(gate.velocity().z(), 0.5, 1e-12);
  EXPECT_NEAR(gate.signedDistance(Vec3(0.115, 0.1, 0.02)), 0.03, 1e-12);  // under it
  gate.advance(1.0);
  EXPECT_NEAR(gate.bottomZ(), 0.15, 1e-12);  // stops at the opening's top
  EXPECT_EQ(gate.velocity().z(), 0.0);
  WallDummies d;
  gate.appendDummies({Vec3(0.05, 0.1, 0.3)}, 0.03, 0, d);
  for (const Vec3& x : d.x) EXPECT_LT(gate.signedDistance(x), 0.0);
  EXPECT_FALSE(d.x.empty());
}

TEST(LBox, ColumnHeightIgnoresDropsAboveTheColumn) {
  // a column of 10 particles 5 mm apart on the floor, three drops 40 mm above it, one outside
  Particles P;
  for (int k = 0; k < 10; ++k) P.x.push_back(Vec3(0.0, 0.0, 0.0025 + 0.005 * k));
  for (int k = 0; k < 3; ++k) P.x.push_back(Vec3(0.001, 0.0, 0.0875 + 0.005 * k));
  P.x.push_back(Vec3(0.05, 0.0, 0.2));
  EXPECT_NEAR(columnHeightAt(P, 0.0, 0.0, 0.01, 0.0025, 0.01), 0.05, 1e-12);
  EXPECT_NEAR(surfaceHeightAt(P, 0.0, 0.0, 0.01, 0.0025), 0.09, 1e-12);  // the drops' height
  EXPECT_NEAR(columnHeightAt(P, 0.0, 0.0, 0.01, 0.0025, 0.05), 0.1,
              1e-12);                                                // a gap the criterion bridges
  EXPECT_EQ(columnHeightAt(P, 0.05, 0.0, 0.01, 0.0025, 0.01), 0.0);  // nothing on the floor there
}

TEST(LBox, MeanDepthIsTheStandingVolumePerArea) {
  // a lattice block 60 x 40 mm, 30 mm deep, spacing 5 mm (particle volume 125 mm^3)
  const double s = 0.005;
  Particles P;
  P.volume_m3 = s * s * s;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 6; ++k) P.x.push_back(Vec3((i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s));
  // a region on the lattice's cell boundaries holds whole columns: the depth exactly
  EXPECT_NEAR(meanDepthIn(P, 0.01, 0.05, 0.005, 0.035, 2 * s), 0.030, 1e-12);
  // a drop 20 mm above the block does not count; the same drop resting on it (on a column
  // inside the rectangle) adds V / A
  const double area = 0.04 * 0.03;
  P.x.push_back(Vec3(0.0275, 0.0175, 0.0525));
  EXPECT_NEAR(meanDepthIn(P, 0.01, 0.05, 0.005, 0.035, 2 * s), 0.030, 1e-12);
  P.x.back().z() = 0.0325;
  EXPECT_NEAR(meanDepthIn(P, 0.01, 0.05, 0.005, 0.035, 2 * s), 0.030 + P.volume_m3 / area, 1e-12);
  // a region off the lattice's cell boundaries: each particle counts with its footprint's share
  P.x.pop_back();
  EXPECT_NEAR(meanDepthIn(P, 0.0123, 0.0471, 0.0061, 0.0339, 2 * s), 0.030, 1e-12);
  // nothing standing there; an empty rectangle
  EXPECT_EQ(meanDepthIn(P, 0.07, 0.09, 0.0, 0.04, 2 * s), 0.0);
  EXPECT_EQ(meanDepthIn(P, 0.02, 0.02, 0.0, 0.04, 2 * s), 0.0);
}

TEST(LBox, RefusesABadDepthRegionAndNamesTheField) {
  LBoxParams p;
  p.spacing_m = 0.02;
  p.run.until_s = 0.01;
  p.depth_wall_margin_spacings = -1.0;
  try {
    runLBox(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("depth_wall_margin_spacings -1 >= 0"), std::string::npos)
        << e.what();
  }
  p.depth_wall_margin_spacings = 2.0;
  p.depth_region_length_m = 0.0;
  try {
    runLBox(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("depth_region_length_mm 0 must be > 0"), std::string::npos)
        << e.what();
  }
}

TEST(LBox, CoarseRunStaysInTheBoxOutOfTheBarsAndItsFrontAdvances) {
  LBoxParams p;
  p.spacing_m = 0.016;
  p.run.until_s = 1.2;
  p.bars = 3;
  // where the scene puts the walls: box [0, xEnd] x [0, W], gate slab [D, D + T] above the
  // opening, bars evenly across the width downstream of it
  const double D = p.leg_depth_m, W = p.width_m, xEnd = D + p.trough_length_m;
  const double T = wallLayersNeeded(p.solver) * p.spacing_m;
  const double gap = (W - p.bars * p.bar_diameter_m) / (p.bars + 1), barX = D + T + p.bar_offset_m;
  long outside = 0, inGate = 0, inBars = 0;
  std::size_t count = 0;
  bool countChanged = false;
  double maxCompression = 0;  // |mean interior kernel sum / S_ref - 1|: the particles' volume
  const LBoxResult r = runLBox(p, {}, [&](const Solver& s, long) {
    const auto& X = s.particles().x;
    if (s.interiorCount() > 0)
      maxCompression =
          std::max(maxCompression, std::abs(s.meanInteriorKernelSum() / s.kernelSumRef() - 1.0));
    if (count == 0) count = X.size();
    countChanged = countChanged || X.size() != count;
    for (const Vec3& x : X) {
      if (x.x() < 0 || x.x() > xEnd || x.y() < 0 || x.y() > W || x.z() < 0) ++outside;
      if (s.time_s() > 0 && x.x() > D && x.x() < D + T && x.z() > p.opening_height_m) ++inGate;
      for (int k = 0; k < p.bars; ++k) {
        const double yb = (k + 1) * gap + (k + 0.5) * p.bar_diameter_m;
        if (x.z() < p.opening_height_m &&
            std::hypot(x.x() - barX, x.y() - yb) < 0.5 * p.bar_diameter_m)
          ++inBars;
      }
    }
  });
  std::printf(
      "lbox: t200 %.3f s, t400 %.3f s, front %.0f mm, H1 %.0f mm, H2 %.0f mm, behind bars %.1f %%, "
      "steps %ld, "
      "particles %d, largest interior kernel-sum deviation %.2f %%\n",
      r.t200_s.value_or(-1), r.t400_s.value_or(-1), 1e3 * r.front_m, 1e3 * r.h1_m, 1e3 * r.h2_m,
      r.behind_bars_pct, r.steps, r.particles, 100 * maxCompression);
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(inGate, 0);
  EXPECT_EQ(inBars, 0);
  EXPECT_FALSE(countChanged);  // no particle lost or removed
  // volume: the particles' volume is fixed, so the fluid's volume changes only with the spacing
  // of the interior particles (their kernel sum; a disordered lattice alone reads 2-4 % more)
  EXPECT_LT(maxCompression, 0.05);
  ASSERT_TRUE(r.t200_s.has_value());
  ASSERT_TRUE(r.t400_s.has_value());
  EXPECT_LT(*r.t200_s, *r.t400_s);
  // the front advances: never back by more than a spacing
  double best = 0;
  for (const auto& s : r.history) {
    EXPECT_GT(s.front_m, best - r.spacing_m) << "at " << s.time_s << " s";
    best = std::max(best, s.front_m);
  }
}

// Reproducible: the same input gives the same output whatever the number of threads and
// however OpenMP hands out the particles (the pair loops are scheduled dynamically, the
// solvers' dot products are summed block by block in a fixed order). A coarse L-box through
// the gate and the bars to 0.3 s: every position and velocity the same to the bit.
TEST(LBox, SameResultToTheBitOnOneAndTwoThreads) {
  LBoxParams p;
  p.spacing_m = 0.016;
  p.run.until_s = 0.3;
  auto run = [&](int threads) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    std::vector<Vec3> x, v;
    const LBoxResult r = runLBox(p, {}, [&](const Solver& s, long) {
      x = s.particles().x;
      v = s.particles().v;
    });
    omp_set_num_threads(before);
    EXPECT_GT(r.steps, 50);
    x.insert(x.end(), v.begin(), v.end());
    return x;
  };
  const std::vector<Vec3> one = run(1), two = run(2), twoAgain = run(2);
  ASSERT_EQ(one.size(), two.size());
  ASSERT_EQ(two.size(), twoAgain.size());
  std::size_t differ = 0, differAgain = 0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    differ += one[i] != two[i] ? 1 : 0;
    differAgain += two[i] != twoAgain[i] ? 1 : 0;
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(differAgain, 0u);
}

// The J-ring scene (EN 12350-12) at a coarse resolution, and the bars it is made of.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/Wall_Cylinders.h"
#include "sim/scenes/SlumpFlowScene.h"

using namespace sccmix::sim;

TEST(Bars, SignedDistanceAndNormalOfASideACapAndAnOpenBase) {
  Cylinder c{Vec3(0, 0, 0), Vec3::UnitZ(), 0.1, 0.008};
  c.capped_base = false;
  const Wall_Cylinders bars({c}, 0.005, 3);
  EXPECT_NEAR(bars.signedDistance(Vec3(0.018, 0, 0.05)), 0.010, 1e-12);  // beside the bar
  EXPECT_NEAR(bars.normal(Vec3(0, 0.018, 0.05)).y(), 1.0, 1e-12);
  EXPECT_NEAR(bars.signedDistance(Vec3(0, 0, 0.103)), 0.003, 1e-12);  // above its top
  EXPECT_NEAR(bars.normal(Vec3(0.001, 0, 0.103)).z(), 1.0, 1e-12);
  EXPECT_NEAR(bars.signedDistance(Vec3(0.011, 0, 0.104)), 0.005, 1e-12);  // by the top edge: 3-4-5
  EXPECT_LT(bars.signedDistance(Vec3(0.002, 0, 0.05)), 0.0);              // inside
  // the base stands on a plate: no end face there, the side goes on
  EXPECT_NEAR(bars.signedDistance(Vec3(0.018, 0, -0.01)), 0.010, 1e-12);
  // dummies: one ring of round(2 pi 5.5 mm / 5 mm) = 7 per 5 mm of height and the axis
  // point for the core (3 mm radius, 28 mm^2 > half of 25 mm^2): 8 per layer, as the bar's
  // section holds pi 8^2 / 5^2 = 8.04 spacings squared; all inside
  WallDummies d;
  bars.appendDummies({}, 0.013, 0, d);
  EXPECT_EQ(d.x.size(), 20u * 8u);
  for (const Vec3& x : d.x) EXPECT_LT(bars.signedDistance(x), 0.0);
}

TEST(JRing, CoarseRunKeepsItsMirrorSymmetryAndNoParticleEntersABar) {
  SlumpFlowParams p;
  p.particles = 3000;
  p.generation = "lattice";
  p.run.until_s = 1.0;
  p.ring = JRing{};
  p.ring->bars = 16;
  p.ring->bar_diameter_m = 0.016;
  double worst = 1e9;  // smallest distance of a particle from a bar's surface over the run
  const double R = 0.5 * p.ring->diameter_m, rb = 0.5 * p.ring->bar_diameter_m;
  const SlumpFlowResult r = runSlumpFlow(p, {}, [&](const Solver& s, long) {
    for (const Vec3& x : s.particles().x) {
      if (x.z() > p.ring->bar_height_m) continue;
      const double phi = std::atan2(x.y(), x.x());
      const int k = static_cast<int>(std::lround(phi / (2 * M_PI / 16) - 0.5));
      const double a = 2 * M_PI * (k + 0.5) / 16;
      worst = std::min(worst, std::hypot(x.x() - R * std::cos(a), x.y() - R * std::sin(a)) - rb);
    }
  });
  ASSERT_TRUE(r.jring.has_value());
  const auto& h = r.jring->outside_height_m;
  std::printf(
      "jring: spread %.1f mm (x %.1f, y %.1f), P_J %.1f mm, centre %.1f mm, outside %.1f %.1f %.1f "
      "%.1f mm, "
      "closest approach to a bar %.2f mm, steps %ld, largest volume error %.2f %%\n",
      1e3 * r.spread_m, 1e3 * r.history.back().diameter_x_m, 1e3 * r.history.back().diameter_y_m,
      1e3 * r.jring->blocking_step_m, 1e3 * r.jring->centre_height_m, 1e3 * h[0], 1e3 * h[1],
      1e3 * h[2], 1e3 * h[3], 1e3 * worst, r.steps, r.max_volume_error_pct);
  // the flow reached and passed the ring
  EXPECT_GT(r.spread_m, 2 * R + 0.05);
  // no particle inside a bar (the wall safeguard keeps them clamp_fraction r0 off)
  EXPECT_GT(worst, 0.0);
  // volume: the interior particles' kernel sum (SlumpFlowResult::max_volume_error_pct) within
  // 8 % (a disordered lattice alone reads 2-4 % more; this coarse run reads 5.2 % with
  // sccNumerics() and the 30 mm plate layer)
  EXPECT_LT(std::abs(r.max_volume_error_pct), 8.0);
  // the ring and the cone keep the mirror symmetries x -> -x, y -> -y and the quarter turn:
  // the diameters agree within two spacings, each mirror pair of outside heights (+x/-x,
  // +y/-y) within two, and the quarter turn maps the x pair's mean on the y pair's within
  // one (the lattice is centred on the axis only to within a spacing; at 3,000 particles x
  // and y differ by up to 1.2 spacings, and a single height, a column of 4-5 particles at
  // this resolution, by up to 1.7 spacings from its mirror image between runs that differ
  // only slightly in the friction layer, while the diameters agree within 0.3 mm)
  EXPECT_NEAR(r.history.back().diameter_x_m, r.history.back().diameter_y_m, 2 * r.spacing_m);
  EXPECT_NEAR(h[0], h[1], 2 * r.spacing_m);
  EXPECT_NEAR(h[2], h[3], 2 * r.spacing_m);
  EXPECT_NEAR(0.5 * (h[0] + h[1]), 0.5 * (h[2] + h[3]), r.spacing_m);
  // the spread never shrinks by more than a spacing (the rank-based front jitters)
  double best = 0;
  for (const auto& s : r.history) {
    EXPECT_GT(s.spread_m, best - r.spacing_m) << "at " << s.time_s << " s";
    best = std::max(best, s.spread_m);
  }
}

// Newtonian dam break: front position against Martin & Moyce (1952), n^2 = 2 column
// (height 2a, width a), data as digitised in PySPH. Quasi-2D: a thin slab, periodic across.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iterator>
#include <vector>

#include "SceneHelpers.h"
#include "sim/measure/FluidVolume.h"

using namespace sccmix::sim;

namespace {
struct MMPoint {
  double T, Z;
};
// (T = t sqrt(2g/a), Z = z/a)
// the points before the front reaches the far wall of the 8a tank
const MMPoint kMartinMoyce[] = {{0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}, {2.547, 2.995},
                                {3.345, 4.134}, {4.034, 4.944}, {4.418, 5.881}, {5.091, 6.980}};
constexpr double kColumnWidth_m = 0.05715;  // a = 2.25 in
constexpr double kSpacing_m = kColumnWidth_m / 16;
constexpr double kG_m_s2 = 9.81;
const double kTimeScale_s = std::sqrt(kColumnWidth_m / (2 * kG_m_s2));  // T = t / kTimeScale_s
constexpr double kPercent = 100.0;
/// A run that takes more steps has a collapsed time step.
constexpr long kMaxSteps = 2000;
/// Bounds of the front's error relative to the experiment: mean over the points, and each.
constexpr double kMaxMeanFrontError = 0.10;
constexpr double kMaxFrontError = 0.20;
/// Bound of the geometric volume's drift.
constexpr double kMaxVolumeDrift = 0.01;

/// Column a wide, 2a high, at the back wall of an 8a tank, free-slip walls; a slab of
/// 8 spacings, periodic across.
Solver makeDamBreak() {
  const double a = kColumnWidth_m, s = kSpacing_m;
  SolverParams p;
  p.density_kg_m3 = 1000;
  p.plastic_viscosity_pa_s = 0.05;
  p.spacing_m = s;
  const double Ly = 8 * s;
  p.domain.periodic[1] = true;
  p.domain.lo = Vec3(0, 0, 0);
  p.domain.hi = Vec3(0, Ly, 0);
  Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(a, Ly, 2 * a), s);
  std::vector<std::unique_ptr<Wall>> walls;
  walls.push_back(
      std::make_unique<Wall_Box>(Vec3(0, 0, 0), Vec3(8 * a, Ly, 4 * a),
                                 std::array<bool, 6>{true, true, false, false, true, false}, s,
                                 scenes::wallLayers(p), p.domain));
  walls[0]->setContact({0.0, 0.0});  // free slip
  return Solver(p, std::move(P), std::move(walls));
}
}  // namespace

// Martin & Moyce's early points lag every numerical solution (the gate's removal), so the
// test bounds the mean error over the points and, more loosely, each point
// (docs/validation.md).
TEST(DamBreak, FrontFollowsMartinMoyce) {
  Solver solver = makeDamBreak();
  const double a = kColumnWidth_m, s = kSpacing_m;
  double maxRel = 0, sumRel = 0;
  for (const MMPoint& m : kMartinMoyce) {
    while (solver.time_s() < m.T * kTimeScale_s) {
      solver.step();
      ASSERT_LT(solver.stats().steps, kMaxSteps)
          << "time step collapsed at t = " << solver.time_s() << " s";
    }
    // front: 3rd farthest particle on the floor, plus half a spacing
    std::vector<double> xs;
    for (const Vec3& x : solver.particles().x)
      if (x.z() < 2 * s) xs.push_back(x.x());
    std::sort(xs.begin(), xs.end(), std::greater<double>());
    const double front = xs[std::min<std::size_t>(2, xs.size() - 1)] + 0.5 * s;
    const double Z = front / a;
    const double rel = std::abs(Z - m.Z) / m.Z;
    maxRel = std::max(maxRel, rel);
    sumRel += rel;
    std::printf("dam break: T %.3f  Z sim %.3f  exp %.3f  (%.1f %%)\n", m.T, Z, m.Z,
                kPercent * rel);
  }
  std::printf("dam break: steps %ld, clamps %ld\n", solver.stats().steps, solver.stats().clamps);
  const double meanRel = sumRel / static_cast<double>(std::size(kMartinMoyce));
  std::printf("dam break: mean error %.1f %%, max %.1f %%\n", kPercent * meanRel,
              kPercent * maxRel);
  EXPECT_LT(meanRel, kMaxMeanFrontError);
  EXPECT_LT(maxRel, kMaxFrontError);
}

// Geometric volume of the collapsing column (colour-function iso-surface,
// sim/measure/FluidVolume.h, counted with the ramp so that it does not alias on the voxel
// grid, and clipped at the tank's walls): the shifting (SolverParams::shifting_coefficient)
// and the free surface's threshold set its drift (docs/validation.md).
TEST(DamBreak, VolumeDriftUnderOnePercent) {
  Solver solver = makeDamBreak();
  FluidVolumeSettings measure;
  measure.ramp = 0.25;
  measure.walls = {{Vec3(0, 0, 0), Vec3(0, 0, 1)},
                   {Vec3(0, 0, 0), Vec3(1, 0, 0)},
                   {Vec3(8 * kColumnWidth_m, 0, 0), Vec3(-1, 0, 0)}};
  auto volume = [&] {
    const Particles& Q = solver.particles();
    return fluidVolume_m3(Q.x, Q.volume_m3, kSpacing_m, solver.params().domain, measure);
  };
  const double v0 = volume();
  double maxDrift = 0;
  for (double T = 0.25; T <= 3.0 + 1e-9; T += 0.25) {
    while (solver.time_s() < T * kTimeScale_s) {
      solver.step();
      ASSERT_LT(solver.stats().steps, kMaxSteps)
          << "time step collapsed at t = " << solver.time_s() << " s";
    }
    const double drift = volume() / v0 - 1;
    maxDrift = std::max(maxDrift, std::abs(drift));
    std::printf("dam break: T %.2f  volume %+.2f %%\n", T, kPercent * drift);
  }
  std::printf("dam break: largest volume drift %.2f %%\n", kPercent * maxDrift);
  EXPECT_LT(maxDrift, kMaxVolumeDrift);
}

// Hydrostatic column: p = rho g depth in a resting column (docs/validation.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "SceneHelpers.h"

using namespace sccmix::sim;

namespace {
constexpr double kPercent = 100.0;
constexpr double kG_m_s2 = 9.81;
/// Bounds of the pressure error below the surface layer, relative to rho g H.
constexpr double kMaxMeanError = 0.05;
constexpr double kMaxError = 0.10;
/// Bound of the column's height change, relative to H.
constexpr double kMaxHeightChange = 0.1;
}  // namespace

TEST(Hydrostatic, PressureMatchesRhoGDepth) {
  const double s = 0.01, H = 0.2, W = 0.1;
  SolverParams p;
  p.density_kg_m3 = 1000;
  p.plastic_viscosity_pa_s = 5.0;  // Newtonian, damps the start-up
  p.spacing_m = s;
  Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(W, W, H), s);
  Solver solver(p, std::move(P), scenes::openTopBox(W, s, p));
  while (solver.time_s() < 0.5) solver.step();
  const Particles& Q = solver.particles();
  // free-surface level of the column's volume, and the mean height of the top layer
  const double zTop = static_cast<double>(Q.size()) * Q.volume_m3 / (W * W);
  double zMax = 0;
  for (const Vec3& x : Q.x) zMax = std::max(zMax, x.z());
  double errSum = 0;
  int count = 0;
  double maxErr = 0;
  const double pBottom = p.density_kg_m3 * kG_m_s2 * H;
  for (std::size_t i = 0; i < Q.size(); ++i) {
    const double depth = zTop - Q.x[i].z();
    if (depth < 2 * s) continue;  // surface layer: P = 0 by construction
    const double err = std::abs(Q.p[i] - p.density_kg_m3 * kG_m_s2 * depth) / pBottom;
    errSum += err;
    maxErr = std::max(maxErr, err);
    ++count;
  }
  const double meanErr = errSum / count;
  RecordProperty("mean_error", std::to_string(meanErr));
  std::printf(
      "hydrostatic: mean error %.3f %%, max %.3f %% of rho g H, column top %.4f m, clamps %ld\n",
      kPercent * meanErr, kPercent * maxErr, zTop, solver.stats().clamps);
  EXPECT_LT(meanErr, kMaxMeanError);
  EXPECT_LT(maxErr, kMaxError);
  double bottom = 1e9;
  for (const Vec3& x : Q.x) bottom = std::min(bottom, x.z());
  EXPECT_GT(bottom, 0.0);  // no penetration of the floor
  std::vector<double> z;
  for (const Vec3& x : Q.x) z.push_back(x.z());
  std::sort(z.begin(), z.end());
  const double z99 = z[static_cast<std::size_t>(0.99 * static_cast<double>(z.size()))];
  std::printf("hydrostatic: highest particle %.4f m, 99th percentile %.4f m\n", zMax, z99);
  // no collapse, no blow-up (the top layer near the side walls rises by about half a
  // spacing in 0.5 s: a known defect of the wall/free-surface corner, docs/validation.md)
  EXPECT_NEAR(z99 + 0.5 * s, H, kMaxHeightChange * H);
}

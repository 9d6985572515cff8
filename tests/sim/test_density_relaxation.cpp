// The PPE's relaxed density-invariance term (Asai et al. 2012) as a rate per second:
// alpha = min(density_relaxation_max, rate * dt) (PressureSettings). A compressed block at
// rest is stepped once with a set dt; the rate form must give exactly what the per-step
// alpha it amounts to gives, and the cap must bind at large steps. Last, the scenes' term is
// one-sided next to the free surface: a block at rest keeps its top layer where it is.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "SceneHelpers.h"
#include "sim/scenes/SccNumerics.h"

using namespace sccmix::sim;

namespace {

/// One step of a lattice block squeezed to 0.97 of its spacing (particle volume s^3), in a
/// box open at the top, at the time step dt_s; returns the positions after the step.
std::vector<Vec3> oneStep(double dt_s, const PressureSettings& pressure) {
  const double s = 0.01, W = 0.08, H = 0.08;
  SolverParams p;
  p.density_kg_m3 = 1000;
  p.plastic_viscosity_pa_s = 1.0;
  p.spacing_m = s;
  p.a3 = 0.0;  // at rest, dt = dt_max
  p.dt_max_s = dt_s;
  p.pressure = pressure;
  Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(W, W, H), s);
  for (Vec3& x : P.x) x *= 0.97;
  Solver solver(p, std::move(P), scenes::openTopBox(W, s, p));
  solver.step();
  EXPECT_DOUBLE_EQ(solver.time_s(), dt_s);
  return solver.particles().x;
}

double maxDifference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

}  // namespace

TEST(DensityRelaxation, RateTimesStepIsThePerStepAlphaUpToItsCap) {
  PressureSettings perStep05, perStep10, perStep30, rate;
  perStep05.density_relaxation = 0.05;
  perStep10.density_relaxation = 0.1;
  perStep30.density_relaxation = 0.3;
  rate.density_relaxation_rate_per_s = 50.0;
  rate.density_relaxation_max = 0.1;
  // 1 ms: 50/s x 1 ms = 0.05, below the cap
  const auto r1 = oneStep(1e-3, rate);
  EXPECT_EQ(maxDifference(r1, oneStep(1e-3, perStep05)), 0.0);
  EXPECT_GT(maxDifference(r1, oneStep(1e-3, perStep10)), 0.0);  // the term does act
  // 6 ms: 0.3, capped at 0.1
  const auto r6 = oneStep(6e-3, rate);
  EXPECT_EQ(maxDifference(r6, oneStep(6e-3, perStep10)), 0.0);
  EXPECT_GT(maxDifference(r6, oneStep(6e-3, perStep30)), 0.0);
  // without the cap (1 by default) 6 ms gives 0.3
  PressureSettings uncapped;
  uncapped.density_relaxation_rate_per_s = 50.0;
  EXPECT_EQ(maxDifference(oneStep(6e-3, uncapped), oneStep(6e-3, perStep30)), 0.0);
}

namespace {
/// Mean vertical shift in one step of the top layer of a lattice block at rest without
/// gravity (8 x 8 x 8 spacings in an open-top box), SCC scenes' numerics, Mix 4's material.
double topLayerShift(bool oneSided) {
  const double s = 0.01, W = 0.08, H = 0.08;
  SolverParams p = sccNumerics();
  p.density_kg_m3 = 2454.0;
  p.plastic_viscosity_pa_s = 9.69;
  p.yield_stress_pa = 12.0;
  p.spacing_m = s;
  p.gravity_m_s2 = Vec3::Zero();  // at rest: dt = dt_max (10 ms), alpha = min(0.1, 50/s dt) = 0.1
  p.pressure.one_sided_near_surface = oneSided;
  Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(W, W, H), s);
  const std::vector<Vec3> x0 = P.x;
  const std::vector<std::int32_t> id0 = P.id;
  Solver solver(p, std::move(P), scenes::openTopBox(W, s, p));
  solver.step();
  double shift = 0;
  int n = 0;
  const Particles& Q = solver.particles();
  for (std::size_t i = 0; i < Q.size(); ++i) {
    const Vec3& start = x0[static_cast<std::size_t>(Q.id[i])];
    if (start.z() < H - s) continue;
    shift += Q.x[i].z() - start.z();
    ++n;
  }
  EXPECT_EQ(n, 64);
  return shift / n;
}
}  // namespace

// At the free surface the kernel sum is deficient because the support is cut, not because the
// material expanded: a two-sided density term reads that as stretching and pulls the surface
// in, a tension that the free surface cannot carry. On the L-box leg's walls it peeled the film
// off as drops that fall at 1.3-2.3 m/s and set the time step for seconds (docs/validation.md).
// The scenes correct only compression next to the surface.
TEST(DensityRelaxation, ScenesDoNotPullAFreeSurfaceAtRestInward) {
  EXPECT_TRUE(sccNumerics().pressure.one_sided_near_surface);
  const double twoSided = topLayerShift(false), oneSided = topLayerShift(true);
  std::printf("top layer of a block at rest, one step: %.3g mm (two-sided), %.3g mm (one-sided)\n",
              1e3 * twoSided, 1e3 * oneSided);
  // measured: -7.7e-3 mm (two-sided) against 1.1e-7 mm (one-sided), spacing 10 mm
  EXPECT_LT(twoSided, -1e-6);  // the two-sided term pulls the skin in (by more than 1e-4 spacings)
  EXPECT_LT(std::abs(oneSided), 0.01 * std::abs(twoSided));
}

// The viscous solve's warm start (SolverParams::viscous_warm_start): a Bingham block at rest
// on a no-slip floor, where the naive start v_n + g dt is a smooth error over the whole plug.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "SceneHelpers.h"

using namespace sccmix::sim;

namespace {
constexpr double kSpacing_m = 0.01;
constexpr int kSteps = 100;
/// Bound of the velocity difference of the two runs, m/s: both solve to the same tolerance,
/// and the plug creeps at a fraction of a mm/s.
constexpr double kMaxVelocityDifference_m_s = 1e-4;
/// The warm start takes at most this share of the cold start's viscous iterations.
constexpr double kMaxIterationShare = 0.75;
/// The runs' times agree to this share plus kTimeSlack_s (the same time steps up to the
/// solver's tolerance).
constexpr double kTimeTolerance = 1e-3;
constexpr double kTimeSlack_s = 1e-9;

Solver makeRestingBlock(bool warmStart) {
  SolverParams p;
  p.density_kg_m3 = 2400;
  p.plastic_viscosity_pa_s = 10;
  p.yield_stress_pa = 200;  // rho g H = 2400 * 9.81 * 0.1 = 2.4 kPa over 0.1 m of side: a plug
  p.spacing_m = kSpacing_m;
  p.viscous_warm_start = warmStart;
  p.viscous.tolerance_relative_to_viscous_force = true;
  Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1), kSpacing_m);
  std::vector<std::unique_ptr<Wall>> walls;
  walls.push_back(std::make_unique<Wall_Box>(
      Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.3), std::array<bool, 6>{true, true, true, true, true, false},
      kSpacing_m, scenes::wallLayers(p), p.domain));
  walls[0]->setContact({1.0, 0.0});  // no slip
  return Solver(p, std::move(P), std::move(walls));
}
}  // namespace

TEST(ViscousWarmStart, SameFlowInFewerIterations) {
  Solver cold = makeRestingBlock(false), warm = makeRestingBlock(true);
  for (int s = 0; s < kSteps; ++s) {
    cold.step();
    warm.step();
  }
  ASSERT_EQ(cold.stats().viscosity_nonconverged, 0);
  ASSERT_EQ(warm.stats().viscosity_nonconverged, 0);
  // same time steps (the flow is the same up to the solver's tolerance)
  EXPECT_NEAR(cold.time_s(), warm.time_s(), kTimeSlack_s + kTimeTolerance * cold.time_s());
  double maxDiff = 0, maxSpeed = 0;
  const Particles &a = cold.particles(), &b = warm.particles();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    maxDiff = std::max(maxDiff, (a.v[i] - b.v[i]).norm());
    maxSpeed = std::max(maxSpeed, a.v[i].norm());
  }
  std::printf(
      "warm start: viscous iterations %ld (cold) vs %ld (warm); max |v| %.3g m/s, max diff %.3g "
      "m/s\n",
      cold.stats().viscosity_iterations, warm.stats().viscosity_iterations, maxSpeed, maxDiff);
  // both solve to the same tolerance: the plug's creep agrees to a tenth of the L-box's
  // level-off speed
  EXPECT_LT(maxDiff, kMaxVelocityDifference_m_s);
  // larger plugs (the L-box's) gain more (docs/validation.md)
  EXPECT_LT(static_cast<double>(warm.stats().viscosity_iterations),
            kMaxIterationShare * static_cast<double>(cold.stats().viscosity_iterations));
}

TEST(ViscousWarmStart, NeedsTheToleranceRelativeToTheViscousForce) {
  SolverParams p;
  p.spacing_m = kSpacing_m;
  p.viscous_warm_start = true;
  p.viscous.tolerance_relative_to_viscous_force = false;
  Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(0.05, 0.05, 0.05), kSpacing_m);
  try {
    Solver s(p, std::move(P), {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tolerance_relative_to_viscous_force"), std::string::npos)
        << e.what();
  }
}

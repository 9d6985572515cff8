// Final spread of a yield-stress fluid on a no-slip plate against Roussel & Coussot (2005),
// and reproducibility (same seed, same result). (Volume drift: DamBreakTest.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/RousselCoussot2005.h"
#include "sim/scenes/SlumpFlowScene.h"

using namespace sccmix::sim;

namespace {
SlumpFlowParams coarseSpread() {
  // Roussel & Coussot's relation is quasi-static (no inertia): a viscous Bingham fluid,
  // lifted at 0.5 m/s (Re ~ 1), on a no-slip plate without friction layer
  SlumpFlowParams p;
  p.solver.density_kg_m3 = 2400;
  p.solver.plastic_viscosity_pa_s = 50.0;
  p.solver.yield_stress_pa = 200.0;
  p.plate_no_slip_fraction = 1.0;  // no-slip plate, as Roussel-Coussot assume
  p.wall_friction_n_s_m = 0.0;
  p.particles = 5000;
  p.generation = "lattice";
  p.lift_speed_m_s = 0.5;
  p.run.max_time_s = 2.5;
  p.stop_front_speed_m_s = 5e-3;  // the regularised (eta_max) fluid creeps at ~1 mm/s
  p.stop_window_s = 0.3;
  return p;
}
}  // namespace

TEST(Spread, RousselCoussotFinalSpread) {
  const SlumpFlowParams p = coarseSpread();
  // step budget: a run that cannot stop within it fails instead of hanging CI
  const SlumpFlowResult r = runSlumpFlow(p, [](const RunProgress& g) { return g.steps < 1500; });
  const double volume = coneVolume_m3(p.cone);
  const double R = rousselCoussotRadius_m(p.solver.density_kg_m3, volume, p.solver.yield_stress_pa);
  std::printf("spread: stopped %d at %.2f s, final %.1f mm, Roussel-Coussot %.1f mm, steps %ld\n",
              r.stopped ? 1 : 0, r.stop_time_s.value_or(-1),
              1e3 * r.final_spread_m.value_or(r.spread_m), 2e3 * R, r.steps);
  ASSERT_TRUE(r.stopped);
  EXPECT_NEAR(*r.final_spread_m, 2 * R, 0.10 * 2 * R);
}

TEST(Spread, SameSeedSameResult) {
  SlumpFlowParams p;
  p.particles = 1500;
  p.generation = "random";
  p.run.until_s = 0.08;
  p.run.settle_s = 0.01;
  p.seed = 42;
  const SlumpFlowResult a = runSlumpFlow(p);
  const SlumpFlowResult b = runSlumpFlow(p);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].spread_m, b.history[i].spread_m);
    EXPECT_EQ(a.history[i].max_speed_m_s, b.history[i].max_speed_m_s);
  }
  EXPECT_EQ(a.steps, b.steps);
  p.seed = 43;  // a different seed gives a different particle set
  const SlumpFlowResult c = runSlumpFlow(p);
  EXPECT_NE(a.history.back().max_speed_m_s, c.history.back().max_speed_m_s);
}

TEST(Spread, YieldStressFromSpreadInvertsRousselCoussot) {
  EXPECT_NEAR(coneVolume_m3(AbramsCone{}), 5.498e-3, 1e-6);  // the Abrams cone holds 5.5 L
  const double R = rousselCoussotRadius_m(2454, 5.498e-3, 12.27);
  EXPECT_NEAR(2 * R, 0.805, 0.002);
  EXPECT_NEAR(rousselCoussotYieldStress_pa(2454, 5.498e-3, 0.4025), 12.27, 0.05);
  // the thesis's 200 Pa: about 460 mm
  EXPECT_NEAR(2 * rousselCoussotRadius_m(2454, 5.498e-3, 200), 0.46, 0.01);
}

// The stop criterion (least-squares slope of the front radius over a window) against
// synthetic fronts sampled every 0.01 s like the scene's.
TEST(Spread, StopCriterionIgnoresFrontJumpsAndFindsTheStop) {
  const double speed = 1e-3, window = 2.0;
  // a front still moving at 3 mm/s (radius), with 1 mm of alternating noise and a 2 mm jump
  // back at 6 s (the particle marking the front changes): never stopped
  std::vector<TimeValue> moving;
  for (int i = 0; i <= 1200; ++i) {
    const double t = 0.01 * i;
    double r = 0.3 + 3e-3 * t + ((i % 7) < 3 ? 1e-3 : -1e-3);
    if (t > 6.0 && t < 6.6) r -= 2e-3;
    moving.push_back({t, 2 * r});
  }
  EXPECT_FALSE(stopTime(moving, speed, window, 0.0).has_value());
  // a front coming to rest: R = R_inf - A exp(-t / tau); its speed A/tau exp(-t/tau) falls
  // below 1 mm/s at t* = tau ln(A / (tau 1 mm/s)); the fit over the last window lags by
  // about half a window
  const double A = 0.1, tau = 3.0;
  std::vector<TimeValue> resting;
  for (int i = 0; i <= 3000; ++i) {
    const double t = 0.01 * i;
    resting.push_back({t, 2 * (0.4 - A * std::exp(-t / tau)) + ((i % 5) < 2 ? 1e-3 : -1e-3)});
  }
  const double tStar = tau * std::log(A / (tau * speed));
  const auto ts = stopTime(resting, speed, window, 0.0);
  ASSERT_TRUE(ts.has_value());
  std::printf("stop: t* %.2f s, found %.2f s\n", tStar, *ts);
  EXPECT_GT(*ts, tStar);
  EXPECT_LT(*ts, tStar + window);
  // the slope of a straight line is exact
  std::vector<TimeValue> line;
  for (int i = 0; i <= 300; ++i) line.push_back({0.01 * i, 0.2 + 0.05 * 0.01 * i});
  EXPECT_NEAR(*trailingSlope(line, line.size() - 1, 1.0), 0.05, 1e-9);
  EXPECT_FALSE(trailingSlope(line, 50, 1.0).has_value());  // less than a window of history
}

TEST(Spread, EndAtASpreadGivesTheWholeRunsT500) {
  SlumpFlowParams p;
  p.particles = 1500;
  p.generation = "lattice";
  p.end_spread_m = 0.5;
  const SlumpFlowResult ended = runSlumpFlow(p);
  ASSERT_TRUE(ended.t500_s.has_value());
  ASSERT_GE(ended.history.size(), 2u);
  // it ends at the first sample at or past 500 mm
  EXPECT_GE(ended.history.back().spread_m, 0.5);
  EXPECT_LT(ended.history[ended.history.size() - 2].spread_m, 0.5);
  p.end_spread_m = 0.0;
  p.run.until_s = ended.history.back().time_s + 0.2;
  const SlumpFlowResult whole = runSlumpFlow(p);
  ASSERT_TRUE(whole.t500_s.has_value());
  EXPECT_EQ(*ended.t500_s, *whole.t500_s);
  EXPECT_GT(whole.steps, ended.steps);
}

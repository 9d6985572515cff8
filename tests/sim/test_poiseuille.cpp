// Plane Poiseuille flow of a Bingham fluid (periodic channel, body force) against the
// analytic profile with its plug of half-width tau_y / G (docs/validation.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "SceneHelpers.h"

using namespace sccmix::sim;

namespace {
constexpr double kPercent = 100.0;
/// Bound of the velocity error relative to the analytic centre-line speed.
constexpr double kMaxError = 0.05;

double analytic(double y, double H, double G, double eta, double tau) {
  const double y0 = tau / G;
  const double ay = std::max(std::abs(y), y0);
  return G / (2 * eta) * (H * H - ay * ay) - tau / eta * (H - ay);
}

double runChannel(double etaMax, double* plugError) {
  const double s = 0.001, H = 0.01, L = 8 * s;
  const double rho = 1000, eta = 1.0, tau = 5.0, G = 1500.0;
  SolverParams p;
  p.density_kg_m3 = rho;
  p.plastic_viscosity_pa_s = eta;
  p.yield_stress_pa = tau;
  p.eta_max_pa_s = etaMax;
  p.spacing_m = s;
  p.gravity_m_s2 = Vec3(G / rho, 0, 0);
  p.shifting = "none";
  p.domain.periodic[0] = p.domain.periodic[2] = true;
  p.domain.lo = Vec3(0, -H, 0);
  p.domain.hi = Vec3(L, H, L);
  Particles P = scenes::latticeBlock(Vec3(0, -H, 0), Vec3(L, H, L), s);
  std::vector<std::unique_ptr<Wall>> walls;
  walls.push_back(std::make_unique<Wall_Box>(
      Vec3(0, -H, 0), Vec3(L, H, L), std::array<bool, 6>{false, false, true, true, false, false}, s,
      scenes::wallLayers(p), p.domain));
  walls[0]->setContact({1.0, 0.0});  // no slip
  Solver solver(p, std::move(P), std::move(walls));
  while (solver.time_s() < 0.8) solver.step();
  std::map<long, std::pair<double, int>> layers;
  for (std::size_t i = 0; i < solver.particles().size(); ++i) {
    auto& e = layers[std::lround(solver.particles().x[i].y() / s * 2)];
    e.first += solver.particles().v[i].x();
    e.second += 1;
  }
  const double umax = analytic(0, H, G, eta, tau);
  double maxErr = 0;
  *plugError = 0;
  for (const auto& [key, e] : layers) {
    double ysum = 0;
    int n = 0;
    for (std::size_t i = 0; i < solver.particles().size(); ++i)
      if (std::lround(solver.particles().x[i].y() / s * 2) == key) {
        ysum += solver.particles().x[i].y();
        ++n;
      }
    const double y = ysum / n, u = e.first / e.second, ua = analytic(y, H, G, eta, tau);
    const double err = std::abs(u - ua) / umax;
    maxErr = std::max(maxErr, err);
    if (std::abs(y) < tau / G) *plugError = std::max(*plugError, err);
    std::printf("poiseuille eta_max %.0e: y %+.4f  u %.5f  analytic %.5f  (%.2f %%)\n", etaMax, y,
                u, ua, kPercent * err);
  }
  return maxErr;
}
}  // namespace

TEST(Poiseuille, BinghamProfileWithPlug) {
  double plug = 0;
  const double err = runChannel(1e4, &plug);
  EXPECT_LT(err, kMaxError);
  EXPECT_LT(plug, kMaxError);
}

TEST(Poiseuille, ConvergedInViscosityCap) {
  // the cap on eta_eff (1e4 Pa s default) does not change the result
  double plugA = 0, plugB = 0;
  const double a = runChannel(1e3, &plugA);
  const double b = runChannel(1e5, &plugB);
  EXPECT_LT(a, kMaxError);
  EXPECT_LT(b, kMaxError);
}

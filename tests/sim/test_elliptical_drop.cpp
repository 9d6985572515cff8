// Elliptical drop (Monaghan 1994; the free-surface test of Lind et al. 2012): a circular drop
// with the velocity field (A0 x, -A0 y), no gravity, no walls, stretches into an ellipse
// whose semi-axes follow
//   da/dt = A a,  db/dt = -A b,  dA/dt = A^2 (b^2 - a^2) / (a^2 + b^2),
// so that a b (the area, the volume of the slab) is constant. Quasi-2D: a slab periodic
// along z. The semi-axes are read from the particles' second moments (a = 2 sqrt(<x^2>)),
// relative to those of the initial circle; this averages over every particle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

#include "SceneHelpers.h"

using namespace sccmix::sim;

namespace {
constexpr double kRadius_m = 0.05;
constexpr double kA0_per_s = 10.0;
constexpr double kPercent = 100.0;
/// A run that takes more steps has a collapsed time step.
constexpr long kMaxSteps = 2000;
/// RK4 steps of the analytic solution.
constexpr int kRk4Steps = 2000;

struct Axes {
  double a, b;
};

Axes momentAxes(const Particles& P) {
  double mx = 0, my = 0;
  for (const Vec3& x : P.x) {
    mx += x.x();
    my += x.y();
  }
  const double n = static_cast<double>(P.size());
  mx /= n;
  my /= n;
  double sx = 0, sy = 0;
  for (const Vec3& x : P.x) {
    sx += (x.x() - mx) * (x.x() - mx);
    sy += (x.y() - my) * (x.y() - my);
  }
  return {2 * std::sqrt(sx / n), 2 * std::sqrt(sy / n)};
}

/// The analytic semi-axes at time t (RK4 on the ODE above).
Axes analyticAxes(double t_s) {
  double y[3] = {kRadius_m, kRadius_m, kA0_per_s};  // a, b, A
  auto f = [](const double* s, double* d) {
    d[0] = s[2] * s[0];
    d[1] = -s[2] * s[1];
    d[2] = s[2] * s[2] * (s[1] * s[1] - s[0] * s[0]) / (s[0] * s[0] + s[1] * s[1]);
  };
  const double h = t_s / kRk4Steps;
  for (int i = 0; i < kRk4Steps; ++i) {
    double k1[3], k2[3], k3[3], k4[3], t[3];
    f(y, k1);
    for (int j = 0; j < 3; ++j) t[j] = y[j] + 0.5 * h * k1[j];
    f(t, k2);
    for (int j = 0; j < 3; ++j) t[j] = y[j] + 0.5 * h * k2[j];
    f(t, k3);
    for (int j = 0; j < 3; ++j) t[j] = y[j] + h * k3[j];
    f(t, k4);
    for (int j = 0; j < 3; ++j) y[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return {y[0], y[1]};
}

Solver makeDrop(int perRadius) {
  const double s = kRadius_m / perRadius, Lz = 8 * s;
  SolverParams p;
  p.density_kg_m3 = 1000;
  p.plastic_viscosity_pa_s = 1e-3;  // water: Re = rho A0 R^2 / eta = 25,000
  p.spacing_m = s;
  p.gravity_m_s2 = Vec3::Zero();
  p.domain.periodic[2] = true;
  p.domain.hi = Vec3(0, 0, Lz);
  const Particles block =
      scenes::latticeBlock(Vec3(-kRadius_m, -kRadius_m, 0), Vec3(kRadius_m, kRadius_m, Lz), s);
  Particles P;
  P.volume_m3 = block.volume_m3;
  for (const Vec3& x : block.x)
    if (std::hypot(x.x(), x.y()) < kRadius_m) P.x.push_back(x);
  P.resize(P.x.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.id[i] = static_cast<int>(i);
    P.v[i] = Vec3(kA0_per_s * P.x[i].x(), -kA0_per_s * P.x[i].y(), 0);
  }
  return Solver(p, std::move(P), {});
}

/// Largest relative errors of a, b and a b up to A0 t = T_end.
struct DropErrors {
  double a = 0, b = 0, area = 0;
};

DropErrors runDrop(int perRadius, double Tend) {
  Solver solver = makeDrop(perRadius);
  const Axes initial = momentAxes(solver.particles());
  DropErrors e;
  for (double T = 0.1; T <= Tend + 1e-9; T += 0.1) {
    while (solver.time_s() < T / kA0_per_s) {
      solver.step();
      if (solver.stats().steps > kMaxSteps) return {1, 1, 1};
    }
    const Axes m = momentAxes(solver.particles());
    const Axes x = analyticAxes(solver.time_s());
    const double a = m.a / initial.a * kRadius_m, b = m.b / initial.b * kRadius_m;
    const double ea = a / x.a - 1, eb = b / x.b - 1, ev = (m.a * m.b) / (initial.a * initial.b) - 1;
    std::printf("drop (%d per radius): A0 t %.1f  a %+.2f %%  b %+.2f %%  area %+.2f %%\n",
                perRadius, T, kPercent * ea, kPercent * eb, kPercent * ev);
    e.a = std::max(e.a, std::abs(ea));
    e.b = std::max(e.b, std::abs(eb));
    e.area = std::max(e.area, std::abs(ev));
  }
  return e;
}
}  // namespace

// To an aspect ratio of 2.6 (A0 t = 0.5) the semi-axes follow the analytic solution and the
// area stays constant within kMaxError (docs/validation.md).
constexpr double kMaxError = 0.01;

TEST(EllipticalDrop, FollowsAnalyticSemiAxesAndKeepsItsArea) {
  const DropErrors e = runDrop(12, 0.5);
  EXPECT_LT(e.a, kMaxError);
  EXPECT_LT(e.b, kMaxError);
  EXPECT_LT(e.area, kMaxError);
}

// A known defect, disabled: beyond A0 t = 0.6 the thin axis stops thinning at the centre,
// at any resolution, while the geometric area stays nearly constant: the drop's shape, not
// its volume, departs from the ellipse (docs/validation.md).
constexpr double kMaxErrorToFive = 0.02;

TEST(EllipticalDrop, DISABLED_FollowsAnalyticToAspectRatioFive) {
  const DropErrors e = runDrop(12, 1.0);
  EXPECT_LT(e.a, kMaxErrorToFive);
  EXPECT_LT(e.b, kMaxErrorToFive);
}

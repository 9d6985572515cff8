// Periodic Taylor-Green vortex (no free surface, no wall: a pure Neumann pressure problem).
// At low Reynolds number the velocity decays as exp(-3 nu k^2 t) for
//   u = U sin kx cos ky cos kz,  v = -U cos kx sin ky cos kz,  w = 0,
// so the decay rate is an analytic oracle for the viscous operator, and the run checks
// that the singular PPE of a fully periodic box is solved stably.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SceneHelpers.h"

using namespace sccmix::sim;

namespace {
constexpr double kPercent = 100.0;
/// Bound of the fine run's decay-rate error.
constexpr double kMaxRateError = 0.05;
/// The fine run's error is at most this share of the coarse run's (convergence).
constexpr double kMaxErrorRatio = 0.7;
/// Bound of max|v| / max|v(0)| over a run (the flow only decays, up to rounding).
constexpr double kMaxSpeedRatio = 1.001;

struct DecayResult {
  double rate_per_s;       ///< fitted from the kinetic energy, E ~ exp(-2 lambda t)
  double analytic_per_s;   ///< 3 nu k^2
  double max_speed_ratio;  ///< max over the run of max|v| / max|v(0)|
};

DecayResult runTaylorGreen(int perWavelength) {
  const double L = 0.1, s = L / perWavelength, U = 1.0, k = 2 * M_PI / L;
  SolverParams p;
  p.density_kg_m3 = 1000;
  p.plastic_viscosity_pa_s = 10.0;  // Re = U / (k nu) = 1.6
  p.spacing_m = s;
  p.gravity_m_s2 = Vec3::Zero();
  p.dt_max_s = 1e-4;  // lambda dt = 0.012: the time error is below 1 % of lambda
  for (int a = 0; a < 3; ++a) p.domain.periodic[a] = true;
  p.domain.lo = Vec3(0, 0, 0);
  p.domain.hi = Vec3(L, L, L);
  Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(L, L, L), s);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3& x = P.x[i];
    P.v[i] = U * Vec3(std::sin(k * x.x()) * std::cos(k * x.y()) * std::cos(k * x.z()),
                      -std::cos(k * x.x()) * std::sin(k * x.y()) * std::cos(k * x.z()), 0.0);
  }
  Solver solver(p, std::move(P), {});
  auto energy = [&] {
    double e = 0;
    for (const Vec3& v : solver.particles().v) e += v.squaredNorm();
    return e;
  };
  const double e0 = energy(), v0 = solver.maxSpeed_m_s();
  const double nu = p.plastic_viscosity_pa_s / p.density_kg_m3;
  double maxRatio = 1;
  while (solver.time_s() < 0.008 && solver.stats().steps < 400) {  // 80 steps at dt_max
    solver.step();
    maxRatio = std::max(maxRatio, solver.maxSpeed_m_s() / v0);
  }
  EXPECT_GE(solver.time_s(), 0.008) << "time step collapsed at t = " << solver.time_s() << " s";
  return {-std::log(energy() / e0) / (2 * solver.time_s()), 3 * nu * k * k, maxRatio};
}
}  // namespace

TEST(TaylorGreen, ViscousDecayConvergesToAnalytic) {
  const DecayResult coarse = runTaylorGreen(12), fine = runTaylorGreen(24);
  const double errCoarse = std::abs(coarse.rate_per_s / coarse.analytic_per_s - 1);
  const double errFine = std::abs(fine.rate_per_s / fine.analytic_per_s - 1);
  std::printf(
      "taylor-green: decay rate %.2f /s (12 per wavelength), %.2f /s (24), analytic %.2f /s: "
      "errors %.1f %%, %.1f %%\n",
      coarse.rate_per_s, fine.rate_per_s, fine.analytic_per_s, kPercent * errCoarse,
      kPercent * errFine);
  EXPECT_LT(errFine, kMaxRateError);
  EXPECT_LT(errFine, kMaxErrorRatio * errCoarse);  // converges as the resolution rises
  // the flow only decays: a pinned pressure would make the stagnation points sinks that the
  // particles collapse into
  EXPECT_LT(fine.max_speed_ratio, kMaxSpeedRatio);
  EXPECT_LT(coarse.max_speed_ratio, kMaxSpeedRatio);
}

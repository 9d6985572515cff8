// A Bingham film falling down a vertical wall with the scenes' slip with friction, against
// the analytic steady profile (Nusselt's film with a slip velocity and a plug). This is the
// flow of the concrete left on the L-box leg's walls, whose drainage sets the late levelling
// (docs/validation.md). Periodic along the wall (gravity along +x, and z), wall at y = 0, free
// surface at y = h, run with the SCC scenes' numerics (sccNumerics()).
//
// Steady state: the shear stress tau(y) = rho g (h - y) balances gravity; the wall's friction
// gives the slip velocity u_s = rho g h r0_ref^2 / c (WallContact, tau_w = (c / r0_ref^2) u);
// the material yields below y_p = h - tau_y / (rho g) and moves as a plug above:
//   u(y) = u_s + (rho g (h y - y^2 / 2) - tau_y y) / eta        (y <= y_p),  u(y_p) above.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "SceneHelpers.h"
#include "sim/scenes/SccNumerics.h"

using namespace sccmix::sim;

namespace {

// Mix 4 (12 Pa: its 805 mm spread by Roussel and Coussot's relation) and the thesis's friction;
// a 16 mm film settles in rho h^2 / eta = 0.065 s
constexpr double kRho = 2454.0, kEta = 9.69, kTauY = 12.0, kFriction = 0.55, kG = 9.81;
constexpr double kFilm_m = 0.016, kUntil_s = 0.3;

struct FilmResult {
  double flux_m2_s = 0, analyticFlux_m2_s = 0;  ///< per unit width
  double surface_m_s = 0, analyticSurface_m_s = 0;
  double worstLayer = 0;  ///< largest |u - u_analytic| / u_analytic(h) over the layers
};

/// A film of kFilm_m in `layers` lattice layers, run to kUntil_s; noSlip: a no-slip wall
/// instead; atSurface: the friction's slip law read at the wall surface (WallContact).
FilmResult runFilm(int layers, bool noSlip, bool atSurface = false) {
  const double h = kFilm_m, s = h / layers, L = 8 * s;
  SolverParams p = sccNumerics();
  p.density_kg_m3 = kRho;
  p.plastic_viscosity_pa_s = kEta;
  p.yield_stress_pa = kTauY;
  p.spacing_m = s;
  p.gravity_m_s2 = Vec3(kG, 0, 0);
  p.domain.periodic[0] = p.domain.periodic[2] = true;
  p.domain.lo = Vec3(0, 0, 0);
  p.domain.hi = Vec3(L, 2 * h, L);
  Particles P = scenes::latticeBlock(Vec3(0, 0, 0), Vec3(L, h, L), s);
  std::vector<std::unique_ptr<Wall>> walls;
  walls.push_back(
      std::make_unique<Wall_Box>(Vec3(0, 0, 0), Vec3(L, 2 * h, L),
                                 std::array<bool, 6>{false, false, true, false, false, false}, s,
                                 scenes::wallLayers(p), p.domain));
  // the scenes' walls: free slip with the thesis's friction; or no slip
  walls[0]->setContact({noSlip ? 1.0 : 0.0, noSlip ? 0.0 : kFriction, 0.0, atSurface});
  Solver solver(p, std::move(P), std::move(walls));
  while (solver.time_s() < kUntil_s) solver.step();

  const double rref = p.viscous.friction_reference_spacing_m;
  const double us = noSlip ? 0.0 : kRho * kG * h * rref * rref / kFriction;
  const double yp = std::max(0.0, h - kTauY / (kRho * kG));
  auto analytic = [&](double y) {
    const double yy = std::min(y, yp);
    return us + (kRho * kG * (h * yy - 0.5 * yy * yy) - kTauY * yy) / kEta;
  };
  FilmResult r;
  // the lattice's layers at (k + 1/2) s stay layers in this flow (no normal velocity)
  std::map<long, std::pair<double, int>> byLayer;
  for (std::size_t i = 0; i < solver.particles().size(); ++i) {
    auto& e = byLayer[std::lround(solver.particles().x[i].y() / s - 0.5)];
    e.first += solver.particles().v[i].x();
    e.second += 1;
  }
  const double uh = analytic(h);
  for (const auto& [k, e] : byLayer) {
    const double y = (static_cast<double>(k) + 0.5) * s, u = e.first / e.second;
    r.worstLayer = std::max(r.worstLayer, std::abs(u - analytic(y)) / uh);
    r.flux_m2_s += u * s;
    r.analyticFlux_m2_s += analytic(y) * s;  // midpoint rule, as the particles sample it
  }
  r.surface_m_s = byLayer.rbegin()->second.first / byLayer.rbegin()->second.second;
  r.analyticSurface_m_s = analytic(h - 0.5 * s);
  std::printf(
      "%s%s film of %d layers (h %.1f mm): flux %.4g m^2/s (analytic %.4g, %+.2f %%), top layer "
      "%.4f m/s "
      "(analytic %.4f), slip %.4f m/s, worst layer %.2f %% of the surface speed, steps %ld\n",
      noSlip ? "no-slip" : "friction", atSurface ? " (at the surface)" : "", layers, 1e3 * h,
      r.flux_m2_s, r.analyticFlux_m2_s, 100 * (r.flux_m2_s / r.analyticFlux_m2_s - 1),
      r.surface_m_s, r.analyticSurface_m_s, us, 100 * r.worstLayer, solver.stats().steps);
  return r;
}

double fluxError(const FilmResult& r) {
  return r.flux_m2_s / r.analyticFlux_m2_s - 1.0;
}

}  // namespace

// Both walls converge at first order: the error halves with the spacing (measured: friction
// -25.0 / -12.1 / -5.5 %, no slip +21.5 / +9.6 / +5.4 % at 4 / 8 / 16 layers). The friction,
// a drag on the particles within one spacing of the wall, acts at their centres, half a
// spacing in: the film is held back by about s / h; the no-slip wall's dummies (Morris'
// extrapolation capped at 1.5) hold it too little. A film one or two spacings thick, as on
// the L-box leg's walls, is not resolved (docs/validation.md).
TEST(FallingFilm, DrainsAtTheAnalyticRateToFirstOrderInTheSpacing) {
  for (const bool noSlip : {false, true}) {
    const FilmResult r8 = runFilm(8, noSlip), r16 = runFilm(16, noSlip);
    const double e8 = fluxError(r8), e16 = fluxError(r16);
    EXPECT_LT(std::abs(e8), 0.15) << (noSlip ? "no slip" : "friction");
    EXPECT_LT(std::abs(e16), 0.6 * std::abs(e8)) << (noSlip ? "no slip" : "friction");
    EXPECT_LT(std::abs(e16), 0.07) << (noSlip ? "no slip" : "friction");
    EXPECT_LT(r16.worstLayer, 0.07)
        << (noSlip ? "no slip" : "friction");  // the profile, layer by layer
  }
}

// The same slip law read at the wall surface (WallContact::friction_at_surface: the contact
// particle at distance d sees k / (1 + k d / eta)) removes the half-spacing lag: measured
// +4.8 / +3.5 % at 8 / 16 layers, the no-slip wall's remaining overshoot, against -12.1 / -5.5 %.
// Not the scenes' default: it is a weaker wall for the same c (L-box at 17,182 particles: t400
// 0.438 s against 0.575 s, level-off 2.86 s against 5.47 s; docs/validation.md).
TEST(FallingFilm, FrictionReadAtTheWallSurfaceRemovesTheHalfSpacingLag) {
  const double thesis8 = fluxError(runFilm(8, false));
  const double surface8 = fluxError(runFilm(8, false, true)),
               surface16 = fluxError(runFilm(16, false, true));
  EXPECT_LT(std::abs(surface8), 0.5 * std::abs(thesis8));
  EXPECT_LT(std::abs(surface16), 0.05);
}

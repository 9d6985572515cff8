// Shared wall and friction terms of the Morris (1997) viscous operator (internal).
#pragma once

#include <algorithm>
#include <cmath>

#include "sim/StepData.h"

namespace sccmix::sim::detail {

/// Floor of a fluid particle's distance from the wall in the extrapolation below, in
/// spacings (a particle on the wall surface keeps a finite factor).
constexpr double kMinWallDistanceSpacings = 1e-3;
/// Cap of the extrapolation factor f of the dummies' velocity (Morris et al. 1997).
constexpr double kMaxExtrapolation = 1.5;

/// Diagonal block and right-hand side contributions of walls and friction for particle a:
/// D += sum_w k_aw M_w + sum_c cf P_t;  rhs += sum_w k_aw M_w v_w + sum_c cf P_t v_wall.
///
/// Wall friction (the thesis's slip with friction, c in N s/m per particle of the thesis's
/// size r0_ref = refSpacing): a tangential drag on the fluid within the friction layer of
/// thickness delta of a wall (WallContact::friction_layer_m, or one spacing), per unit volume
///   cf = c / (r0_ref^2 delta),
/// so that the wall shear stress at a slip velocity u is tau_w = cf delta u = (c / r0_ref^2) u
/// whatever the resolution and the layer.
inline void wallTerms(const StepData& d, int a, double etaA, double refSpacing, Mat3& D,
                      Vec3& rhs) {
  const NeighbourRow row = d.nl.row(a);
  const int nf = row.fluid();
  const int n = row.size();
  const double V = d.volume_m3;
  const auto& walls = *d.walls;
  for (int k = nf; k < n; ++k) {
    const std::size_t w = static_cast<std::size_t>(row.j(k) - d.nF);
    const Vec3 r = row.r(k);
    const double kaw = V * 2.0 * etaA * (-row.F(k));
    const double beta =
        walls[static_cast<std::size_t>(d.dummies.wall[w])]->contact().no_slip_fraction;
    const Vec3& nw = d.dummies.n[w];
    const Mat3 M = beta * Mat3::Identity() + (1.0 - beta) * nw * nw.transpose();
    // Morris et al. (1997): the dummy's velocity is extrapolated across the wall surface,
    // v_a - v_w = f (v_a - v_wall), f = min(1.5, 1 + d_w / d_a), so that the no-slip
    // condition holds at the wall surface, not at the dummies.
    const int wi = d.dummies.wall[w];
    const double da = std::max(d.distanceToWall(a, wi), kMinWallDistanceSpacings * d.spacing_m);
    const double dw = std::max(0.0, -r.dot(nw) - da);
    const double f = std::min(kMaxExtrapolation, 1.0 + dw / da);
    D += (kaw * f) * M;
    rhs += (kaw * f) * (M * walls[static_cast<std::size_t>(wi)]->velocity());
  }
  const StepData::ContactInfo& c = d.contact[static_cast<std::size_t>(a)];
  for (int q = 0; q < StepData::ContactInfo::kMaxWalls; ++q) {
    if (c.wall[q] < 0) continue;
    const Wall* wall = walls[static_cast<std::size_t>(c.wall[q])];
    const double layer =
        wall->contact().friction_layer_m > 0 ? wall->contact().friction_layer_m : d.spacing_m;
    double cf = wall->contact().friction_n_s_m / (refSpacing * refSpacing * layer);
    if (cf <= 0) continue;
    if (wall->contact().friction_at_surface && wall->contact().friction_layer_m <= 0 && etaA > 0) {
      const double k = wall->contact().friction_n_s_m / (refSpacing * refSpacing);
      const double dist = std::max(0.0, d.distanceToWall(a, c.wall[q]));
      cf /= 1.0 + k * dist / etaA;
    }
    const Mat3 Pt = Mat3::Identity() - c.n[q] * c.n[q].transpose();
    D += cf * Pt;
    rhs += cf * (Pt * wall->velocity());
  }
}

}  // namespace sccmix::sim::detail

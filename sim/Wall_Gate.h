// The L-box gate (EN 12350-10): a vertical slab across the trough that slides up.
#pragma once

#include "sim/Wall.h"

namespace sccmix::sim {

/// Slab x in [x0, x0 + T], y in [y0, y1], z in [z_bottom(t), z_top], T = layers r0: the gate
/// and the front wall of the L-box's vertical leg above it, a wall on both faces. From
/// lift_start_s its lower edge rises at lift_speed_m_s (the whole slab moves up; its dummies
/// move with it) until it reaches `opening_m` above the floor, where it stops; a speed <= 0
/// lifts it at once. Dummy particles fill the slab on a lattice of spacing r0 aligned with
/// its lower edge.
class Wall_Gate : public Wall {
 public:
  Wall_Gate(double x0_m, double y0_m, double y1_m, double z_top_m, double opening_m,
            double spacing_m, int layers, double lift_speed_m_s, double lift_start_s);
  std::string name() const override { return "gate"; }
  double signedDistance(const Vec3& x) const override;
  Vec3 normal(const Vec3& x) const override;
  Vec3 velocity() const override { return Vec3(0, 0, moving_ ? speed_ : 0.0); }
  void advance(double time_s) override;
  void appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                     WallDummies& out) const override;
  double bottomZ() const { return zb_; }
  double downstreamX() const { return x0_ + T_; }

 private:
  /// Vector from the nearest point of the slab to x (zero inside) and the signed distance.
  double distance(const Vec3& x, Vec3* away) const;
  double x0_, y0_, y1_, ztop_, opening_, s_, T_, speed_, start_;
  double zb_ = 0.0;
  bool moving_ = false;
};

}  // namespace sccmix::sim

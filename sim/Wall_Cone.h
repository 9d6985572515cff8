// The Abrams cone of the slump-flow test (EN 12350-8): a frustum of dummy particles that
// rises and is taken away.
#pragma once

#include <string>
#include <vector>

#include "sim/Wall.h"

namespace sccmix::sim {

/// Frustum (Abrams cone) standing on z = 0, axis along z through the origin, inner radius
/// r_bottom at its lower rim and r_top at its upper rim, wall thickness `layers` r0.
/// Dummy particles sit on rings along the slant in layers behind the inner surface.
/// The cone rises at lift_speed_m_s from time lift_start_s. Only the inner surface is a
/// wall (fluid leaves under the rising rim). Once its rim reaches the removal height the
/// cone is taken away, as in the lab: from then on it bounds nothing and has no dummies.
class Wall_Cone : public Wall {
 public:
  Wall_Cone(double r_bottom_m, double r_top_m, double height_m, double spacing_m, int layers,
            double lift_speed_m_s, double lift_start_s);
  std::string name() const override { return "cone"; }
  double signedDistance(const Vec3& x) const override;
  Vec3 normal(const Vec3& x) const override;
  Vec3 velocity() const override { return Vec3(0, 0, lifting_ && !removed_ ? liftSpeed_ : 0.0); }
  void advance(double time_s) override;
  void appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                     WallDummies& out) const override;
  double bottomZ() const { return zb_; }
  /// signedDistance() of the cone where it is (or was, once taken away).
  double innerDistance(const Vec3& x) const;
  /// Rim height above the plate at which the cone is taken away (default: never).
  void setRemovalHeight(double rim_height_m) { removalHeight_ = rim_height_m; }
  bool removed() const { return removed_; }
  std::size_t dummyCount() const { return base_.size(); }

 private:
  double r1_, r2_, H_, s_, T_, liftSpeed_, liftStart_;
  double zb_ = 0.0;
  bool lifting_ = false;
  double removalHeight_ = kFar;
  bool removed_ = false;
  double nr_, nz_;  // inward unit normal of the inner surface in the (r, z) plane
  std::vector<Vec3> base_, baseN_;
};

}  // namespace sccmix::sim

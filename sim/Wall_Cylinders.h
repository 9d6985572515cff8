// Solid round bars (reinforcement of the J-ring and the L-box): a set of finite cylinders,
// fluid outside, as one wall of dummy particles.
#pragma once

#include <vector>

#include "sim/Wall.h"

namespace sccmix::sim {

/// One bar: axis from `base` along the unit vector `axis` for `length_m`, radius `radius_m`.
struct Cylinder {
  Vec3 base;
  Vec3 axis;
  double length_m;
  double radius_m;
  bool capped_base = true;  ///< false: the base stands on another wall (no end face there)
  bool capped_end = true;   ///< false: the far end meets another wall
};

/// Bars as one wall. Signed distance = distance to the nearest bar's surface (its side, or
/// a flat end cap), > 0 outside. Dummy particles fill each bar to `layers` spacings below its
/// surface, on rings at spacing r0 along the axis: the ring of radius R - (k + 1/2) r0 carries
/// round(2 pi (R - (k + 1/2) r0) / r0) dummies, each standing for about r0^3 of the bar, and
/// the core left inside gets the axis point if it holds half a dummy or more. At r0 = 6.2 mm a
/// 16-18 mm bar is one ring of 5-6 dummies (and its axis for 18 mm): as coarse as the
/// thesis's bars at that resolution. Bars stand still; all their dummies are always appended.
class Wall_Cylinders : public Wall {
 public:
  Wall_Cylinders(std::vector<Cylinder> bars, double spacing_m, int layers);
  std::string name() const override { return "bars"; }
  double signedDistance(const Vec3& x) const override;
  Vec3 normal(const Vec3& x) const override;
  void appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                     WallDummies& out) const override;
  const std::vector<Cylinder>& bars() const { return bars_; }
  std::size_t dummyCount() const { return x_.size(); }

 private:
  /// Signed distance to one bar and the outward unit normal there.
  double barDistance(const Cylinder& c, const Vec3& x, Vec3* n) const;
  std::vector<Cylinder> bars_;
  std::vector<Vec3> x_, n_;
};

}  // namespace sccmix::sim

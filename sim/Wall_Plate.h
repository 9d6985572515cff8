// Infinite horizontal plate (the slump's base plate), its dummies generated under the fluid.
#pragma once

#include <string>
#include <vector>

#include "sim/Wall.h"

namespace sccmix::sim {

/// Infinite horizontal plate z = z0 with the fluid above; dummy particles on a square
/// lattice (spacing r0, `layers` layers below z0) are generated only in the columns
/// within one kernel support of fluid particles, so the plate costs nothing far from
/// the fluid.
class Wall_Plate : public Wall {
 public:
  Wall_Plate(double z0_m, double spacing_m, int layers)
      : z0_(z0_m), s_(spacing_m), layers_(layers) {}
  std::string name() const override { return "plate"; }
  double signedDistance(const Vec3& x) const override { return x.z() - z0_; }
  Vec3 normal(const Vec3&) const override { return Vec3::UnitZ(); }
  void appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                     WallDummies& out) const override;

 private:
  double z0_, s_;
  int layers_;
};

}  // namespace sccmix::sim

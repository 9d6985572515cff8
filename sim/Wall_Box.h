// Axis-aligned box of dummy particles (the verification scenes' tanks and channels).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "sim/Wall.h"

namespace sccmix::sim {

/// Axis-aligned box [lo, hi]; `faces` says which of the six faces exist (order
/// x-lo, x-hi, y-lo, y-hi, z-lo, z-hi). Dummies are generated once on a lattice aligned
/// with lo; on periodic axes they span the periodic domain.
class Wall_Box : public Wall {
 public:
  Wall_Box(const Vec3& lo, const Vec3& hi, const std::array<bool, 6>& faces, double spacing_m,
           int layers, const Domain& domain);
  std::string name() const override { return "box"; }
  double signedDistance(const Vec3& x) const override;
  Vec3 normal(const Vec3& x) const override;
  void appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                     WallDummies& out) const override;
  std::size_t dummyCount() const { return x_.size(); }

 private:
  Vec3 lo_, hi_;
  std::array<bool, 6> faces_;
  std::vector<Vec3> x_, n_;
};

}  // namespace sccmix::sim

// Basic types of the SPH engine. SI units everywhere inside sim/.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

namespace sccmix::sim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Computational domain: which axes are periodic and their extent. Non-periodic
/// axes are unbounded (walls bound the fluid there).
struct Domain {
  bool periodic[3] = {false, false, false};
  Vec3 lo = Vec3::Zero();  ///< lower bound of each periodic axis, m
  Vec3 hi = Vec3::Zero();  ///< upper bound of each periodic axis, m

  /// Minimum-image displacement on periodic axes.
  Vec3 minimumImage(Vec3 d) const {
    for (int k = 0; k < 3; ++k) {
      if (periodic[k]) {
        const double len = hi[k] - lo[k];
        d[k] -= len * std::round(d[k] / len);
      }
    }
    return d;
  }
  /// Wraps a position back into the periodic box.
  void wrap(Vec3& x) const {
    for (int k = 0; k < 3; ++k) {
      if (periodic[k]) {
        const double len = hi[k] - lo[k];
        x[k] -= len * std::floor((x[k] - lo[k]) / len);
      }
    }
  }
};

}  // namespace sccmix::sim

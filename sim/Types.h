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

/// A sum of outer products, sum u g^T, held as nine scalars. The pair loops accumulate the
/// velocity gradient's and the moment matrix's terms here instead of in `Mat3 += u *
/// g.transpose()`: Eigen evaluates that product through a stack temporary written with mixed
/// 8- and 16-byte stores, and the 16-byte loads that follow wait for them (a failed store
/// forwarding in every iteration). Each entry is u_i g_j added in the same order, so the sum
/// is the same to the bit.
struct OuterSum {
  double m[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};  ///< column-major, as Mat3
  void add(const Vec3& u, const Vec3& g) {
    const double u0 = u[0], u1 = u[1], u2 = u[2];
    const double g0 = g[0], g1 = g[1], g2 = g[2];
    m[0] += u0 * g0;
    m[1] += u1 * g0;
    m[2] += u2 * g0;
    m[3] += u0 * g1;
    m[4] += u1 * g1;
    m[5] += u2 * g1;
    m[6] += u0 * g2;
    m[7] += u1 * g2;
    m[8] += u2 * g2;
  }
  Mat3 matrix() const { return Eigen::Map<const Mat3>(m); }
};

}  // namespace sccmix::sim

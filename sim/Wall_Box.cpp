#include "sim/Wall_Box.h"

#include <algorithm>
#include <cmath>

namespace sccmix::sim {

namespace {
/// Slack of the lattice count floor(extent / s), in spacings: an extent that is a whole
/// number of spacings up to rounding gets all its layers.
constexpr double kLatticeRounding = 1e-9;
}  // namespace

Wall_Box::Wall_Box(const Vec3& lo, const Vec3& hi, const std::array<bool, 6>& faces,
                   double spacing_m, int layers, const Domain& domain)
    : lo_(lo), hi_(hi), faces_(faces) {
  const double T = layers * spacing_m;
  Vec3 a, b;
  for (int k = 0; k < 3; ++k) {
    if (domain.periodic[k]) {
      a[k] = domain.lo[k];
      b[k] = domain.hi[k];
    } else {
      a[k] = faces[2 * k] ? lo[k] - T : lo[k];
      b[k] = faces[2 * k + 1] ? hi[k] + T : hi[k];
    }
  }
  const double s = spacing_m;
  const long n0 = static_cast<long>(std::floor((b[0] - a[0]) / s + kLatticeRounding));
  const long n1 = static_cast<long>(std::floor((b[1] - a[1]) / s + kLatticeRounding));
  const long n2 = static_cast<long>(std::floor((b[2] - a[2]) / s + kLatticeRounding));
  for (long k = 0; k < n2; ++k)
    for (long j = 0; j < n1; ++j)
      for (long i = 0; i < n0; ++i) {
        const Vec3 p(a[0] + (static_cast<double>(i) + 0.5) * s,
                     a[1] + (static_cast<double>(j) + 0.5) * s,
                     a[2] + (static_cast<double>(k) + 0.5) * s);
        if (signedDistance(p) >= 0) continue;
        // normal: average of the normals of the faces the point is outside of
        Vec3 n = Vec3::Zero();
        for (int ax = 0; ax < 3; ++ax) {
          if (faces_[2 * ax] && p[ax] < lo_[ax]) n[ax] += 1;
          if (faces_[2 * ax + 1] && p[ax] > hi_[ax]) n[ax] -= 1;
        }
        x_.push_back(p);
        n_.push_back(n.normalized());
      }
}

double Wall_Box::signedDistance(const Vec3& x) const {
  double d = kFar;
  for (int ax = 0; ax < 3; ++ax) {
    if (faces_[2 * ax]) d = std::min(d, x[ax] - lo_[ax]);
    if (faces_[2 * ax + 1]) d = std::min(d, hi_[ax] - x[ax]);
  }
  return d;
}

Vec3 Wall_Box::normal(const Vec3& x) const {
  double d = kFar;
  Vec3 n = Vec3::UnitZ();
  for (int ax = 0; ax < 3; ++ax) {
    if (faces_[2 * ax] && x[ax] - lo_[ax] < d) {
      d = x[ax] - lo_[ax];
      n = Vec3::Zero();
      n[ax] = 1;
    }
    if (faces_[2 * ax + 1] && hi_[ax] - x[ax] < d) {
      d = hi_[ax] - x[ax];
      n = Vec3::Zero();
      n[ax] = -1;
    }
  }
  return n;
}

void Wall_Box::appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                             WallDummies& out) const {
  Vec3 flo, fhi;
  fluidBounds(fluidX, support_m, flo, fhi);
  for (std::size_t i = 0; i < x_.size(); ++i) {
    const Vec3& p = x_[i];
    if ((p.array() < flo.array()).any() || (p.array() > fhi.array()).any()) continue;
    out.x.push_back(p);
    out.v.emplace_back(Vec3::Zero());
    out.n.push_back(n_[i]);
    out.wall.push_back(wallIndex);
  }
}

}  // namespace sccmix::sim

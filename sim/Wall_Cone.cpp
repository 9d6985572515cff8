#include "sim/Wall_Cone.h"

#include <algorithm>
#include <cmath>

namespace sccmix::sim {

namespace {
/// Fewest dummies on a ring (a ring near the axis still closes around it).
constexpr int kMinRingDummies = 6;
/// Distance from the axis, m, below which the normal is taken as vertical.
constexpr double kOnAxis_m = 1e-12;
/// Start of the fluid's running height range, m (beyond any coordinate).
constexpr double kUnbounded_m = 1e300;
}  // namespace

Wall_Cone::Wall_Cone(double r_bottom_m, double r_top_m, double height_m, double spacing_m,
                     int layers, double lift_speed_m_s, double lift_start_s)
    : r1_(r_bottom_m),
      r2_(r_top_m),
      H_(height_m),
      s_(spacing_m),
      T_(layers * spacing_m),
      liftSpeed_(lift_speed_m_s),
      liftStart_(lift_start_s) {
  const double Ls = std::hypot(r2_ - r1_, H_);
  const double tr = (r2_ - r1_) / Ls, tz = H_ / Ls;  // unit tangent along the slant, upwards
  // outward normal (into the wall) = (tz, -tr); inward (into the fluid) = (-tz, tr)
  nr_ = -tz;
  nz_ = tr;
  const int ns = static_cast<int>(std::ceil(Ls / s_));
  const double ds = Ls / ns;
  for (int k = 0; k < layers; ++k) {
    const double off = (k + 0.5) * s_;
    for (int i = 0; i < ns; ++i) {
      const double sl = (i + 0.5) * ds;
      const double r = r1_ + tr * sl - nr_ * off;
      const double z = tz * sl - nz_ * off;
      if (z < 0) continue;
      const int m = std::max(kMinRingDummies, static_cast<int>(std::round(2 * M_PI * r / s_)));
      // rings of successive layers and slant positions turned by half a step
      const double shift = ((i + k) % 2) * 0.5;
      for (int j = 0; j < m; ++j) {
        const double phi = 2 * M_PI * (j + shift) / m;
        base_.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
        baseN_.emplace_back(nr_ * std::cos(phi), nr_ * std::sin(phi), nz_);
      }
    }
  }
}

void Wall_Cone::advance(double time_s) {
  lifting_ = time_s >= liftStart_;
  zb_ = lifting_ ? liftSpeed_ * (time_s - liftStart_) : 0.0;
  if (zb_ >= removalHeight_) {
    zb_ = removalHeight_;
    removed_ = true;
  }
}

double Wall_Cone::signedDistance(const Vec3& x) const {
  return removed_ ? kFar : innerDistance(x);
}

double Wall_Cone::innerDistance(const Vec3& x) const {
  const double zr = x.z() - zb_;
  if (zr < 0 || zr > H_ + 0.5 * s_) return kFar;
  const double r = std::hypot(x.x(), x.y());
  // (r, zr) - (r1, 0) projected on the inward normal
  const double d = (r - r1_) * nr_ + zr * nz_;
  if (d < -T_) return kFar;  // outside the cone wall
  return d;
}

Vec3 Wall_Cone::normal(const Vec3& x) const {
  const double r = std::hypot(x.x(), x.y());
  if (r < kOnAxis_m) return Vec3(0, 0, 1);
  return Vec3(nr_ * x.x() / r, nr_ * x.y() / r, nz_);
}

void Wall_Cone::appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                              WallDummies& out) const {
  if (removed_) return;
  double zmax = -kUnbounded_m, zmin = kUnbounded_m;
  for (const Vec3& p : fluidX) {
    zmax = std::max(zmax, p.z());
    zmin = std::min(zmin, p.z());
  }
  const Vec3 v = velocity();
  for (std::size_t i = 0; i < base_.size(); ++i) {
    const double z = base_[i].z() + zb_;
    if (z > zmax + support_m || z < zmin - support_m) continue;
    out.x.emplace_back(base_[i].x(), base_[i].y(), z);
    out.v.push_back(v);
    out.n.push_back(baseN_[i]);
    out.wall.push_back(wallIndex);
  }
}

}  // namespace sccmix::sim

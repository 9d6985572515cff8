#include "sim/Wall_Gate.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sccmix::sim {

Wall_Gate::Wall_Gate(double x0_m, double y0_m, double y1_m, double z_top_m, double opening_m,
                     double spacing_m, int layers, double lift_speed_m_s, double lift_start_s)
    : x0_(x0_m),
      y0_(y0_m),
      y1_(y1_m),
      ztop_(z_top_m),
      opening_(opening_m),
      s_(spacing_m),
      T_(layers * spacing_m),
      speed_(lift_speed_m_s),
      start_(lift_start_s) {
  if (!(y1_ > y0_) || !(ztop_ > opening_) || !(opening_ > 0))
    throw std::invalid_argument("gate: needs y1 > y0 and a top above the opening height > 0");
}

void Wall_Gate::advance(double time_s) {
  if (time_s < start_) {
    zb_ = 0.0;
    moving_ = false;
  } else if (speed_ <= 0) {
    zb_ = opening_;
    moving_ = false;
  } else {
    zb_ = std::min(opening_, speed_ * (time_s - start_));
    moving_ = zb_ < opening_;
  }
}

double Wall_Gate::distance(const Vec3& x, Vec3* away) const {
  const Vec3 lo(x0_, y0_, zb_), hi(x0_ + T_, y1_, ztop_);
  const Vec3 q = x.cwiseMax(lo).cwiseMin(hi);  // nearest point of the slab
  const Vec3 d = x - q;
  const double out = d.norm();
  if (out > 0) {
    if (away) *away = d / out;
    return out;
  }
  // inside: the nearest face (the signed distance is negative)
  const double faces[6] = {x.x() - lo.x(), hi.x() - x.x(), x.y() - lo.y(),
                           hi.y() - x.y(), x.z() - lo.z(), hi.z() - x.z()};
  int best = 0;
  for (int k = 1; k < 6; ++k)
    if (faces[k] < faces[best]) best = k;
  if (away) {
    Vec3 n = Vec3::Zero();
    n[best / 2] = best % 2 == 0 ? -1.0 : 1.0;
    *away = n;
  }
  return -faces[best];
}

double Wall_Gate::signedDistance(const Vec3& x) const {
  return distance(x, nullptr);
}

Vec3 Wall_Gate::normal(const Vec3& x) const {
  Vec3 n;
  distance(x, &n);
  return n;
}

void Wall_Gate::appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                              WallDummies& out) const {
  // only the part within a kernel support of the fluid's bounding box
  Vec3 flo, fhi;
  fluidBounds(fluidX, support_m, flo, fhi);
  const int nx = std::max(1, static_cast<int>(std::lround(T_ / s_)));
  const int ny = std::max(1, static_cast<int>(std::lround((y1_ - y0_) / s_)));
  const double dy = (y1_ - y0_) / ny;
  const Vec3 v = velocity();
  for (int k = 0;; ++k) {
    const double z = zb_ + (k + 0.5) * s_;
    if (z > ztop_ || z > fhi.z()) break;
    if (z < flo.z()) continue;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec3 p(x0_ + (i + 0.5) * s_, y0_ + (j + 0.5) * dy, z);
        out.x.push_back(p);
        out.v.push_back(v);
        out.n.push_back(normal(p));
        out.wall.push_back(wallIndex);
      }
  }
}

}  // namespace sccmix::sim

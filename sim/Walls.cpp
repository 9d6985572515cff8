#include "sim/Walls.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sccmix::sim {

void Wall_Plate::appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                               WallDummies& out) const {
  // Columns (i, j) of the lattice (i + 0.5) s that lie within one support of a fluid
  // particle close to the plate.
  const int R = static_cast<int>(std::ceil(support_m / s_));
  long imin = 1L << 40, imax = -(1L << 40), jmin = imin, jmax = imax;
  bool any = false;
  for (const Vec3& p : fluidX) {
    if (p.z() - z0_ >= support_m) continue;
    const long i = static_cast<long>(std::floor(p.x() / s_));
    const long j = static_cast<long>(std::floor(p.y() / s_));
    imin = std::min(imin, i);
    imax = std::max(imax, i);
    jmin = std::min(jmin, j);
    jmax = std::max(jmax, j);
    any = true;
  }
  if (!any) return;
  imin -= R;
  jmin -= R;
  imax += R;
  jmax += R;
  const long ni = imax - imin + 1, nj = jmax - jmin + 1;
  std::vector<std::uint8_t> mark(static_cast<std::size_t>(ni * nj), 0);
  const double r2 = support_m * support_m;
  for (const Vec3& p : fluidX) {
    const double dz = p.z() - z0_;
    if (dz >= support_m) continue;
    const long i = static_cast<long>(std::floor(p.x() / s_));
    const long j = static_cast<long>(std::floor(p.y() / s_));
    for (long dj = -R; dj <= R; ++dj) {
      for (long di = -R; di <= R; ++di) {
        const double cx = (static_cast<double>(i + di) + 0.5) * s_ - p.x();
        const double cy = (static_cast<double>(j + dj) + 0.5) * s_ - p.y();
        const double dzc = dz + 0.5 * s_;
        if (cx * cx + cy * cy + dzc * dzc >= r2) continue;
        mark[static_cast<std::size_t>((j + dj - jmin) * ni + (i + di - imin))] = 1;
      }
    }
  }
  for (long j = 0; j < nj; ++j) {
    for (long i = 0; i < ni; ++i) {
      if (!mark[static_cast<std::size_t>(j * ni + i)]) continue;
      const double x = (static_cast<double>(i + imin) + 0.5) * s_;
      const double y = (static_cast<double>(j + jmin) + 0.5) * s_;
      for (int k = 0; k < layers_; ++k) {
        out.x.emplace_back(x, y, z0_ - (k + 0.5) * s_);
        out.v.emplace_back(Vec3::Zero());
        out.n.emplace_back(Vec3::UnitZ());
        out.wall.push_back(wallIndex);
      }
    }
  }
}

void fluidBounds(const std::vector<Vec3>& fluidX, double margin_m, Vec3& lo, Vec3& hi) {
  lo = Vec3::Constant(1e300);
  hi = Vec3::Constant(-1e300);
  for (const Vec3& p : fluidX) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo.array() -= margin_m;
  hi.array() += margin_m;
}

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
  const long n0 = static_cast<long>(std::floor((b[0] - a[0]) / s + 1e-9));
  const long n1 = static_cast<long>(std::floor((b[1] - a[1]) / s + 1e-9));
  const long n2 = static_cast<long>(std::floor((b[2] - a[2]) / s + 1e-9));
  for (long k = 0; k < n2; ++k)
    for (long j = 0; j < n1; ++j)
      for (long i = 0; i < n0; ++i) {
        const Vec3 p(a[0] + (static_cast<double>(i) + 0.5) * s, a[1] + (static_cast<double>(j) + 0.5) * s,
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

Wall_Cone::Wall_Cone(double r_bottom_m, double r_top_m, double height_m, double spacing_m,
                     int layers, double lift_speed_m_s, double lift_start_s)
    : r1_(r_bottom_m), r2_(r_top_m), H_(height_m), s_(spacing_m), T_(layers * spacing_m),
      liftSpeed_(lift_speed_m_s), liftStart_(lift_start_s) {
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
      const int m = std::max(6, static_cast<int>(std::round(2 * M_PI * r / s_)));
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
  if (r < 1e-12) return Vec3(0, 0, 1);
  return Vec3(nr_ * x.x() / r, nr_ * x.y() / r, nz_);
}

void Wall_Cone::appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                              WallDummies& out) const {
  if (removed_) return;
  double zmax = -1e300, zmin = 1e300;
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

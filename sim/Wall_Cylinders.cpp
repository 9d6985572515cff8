#include "sim/Wall_Cylinders.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace sccmix::sim {

namespace {
/// |axis . z| below which z serves to build the vectors across the axis (else x).
constexpr double kHelperAxisLimit = 0.9;
/// Smallest ring radius, in spacings (a smaller core gets the axis point instead).
constexpr double kMinRingRadiusSpacings = 0.25;
/// Fewest dummies on a ring.
constexpr int kMinRingDummies = 3;
/// The core inside the rings gets the axis point if its area is this many spacings^2 or more
/// (half a dummy).
constexpr double kCoreAreaSpacings2 = 0.5;
/// Distance from the axis, m, below which a point's radial direction is undefined.
constexpr double kOnAxis_m = 1e-12;
}  // namespace

Wall_Cylinders::Wall_Cylinders(std::vector<Cylinder> bars, double spacing_m, int layers)
    : bars_(std::move(bars)) {
  const double s = spacing_m;
  for (Cylinder& c : bars_) {
    if (!(c.radius_m > 0) || !(c.length_m > 0))
      throw std::invalid_argument("bar radius and length must be positive");
    c.axis.normalize();
    // two unit vectors across the axis
    const Vec3 helper = std::abs(c.axis.z()) < kHelperAxisLimit ? Vec3::UnitZ() : Vec3::UnitX();
    const Vec3 e1 = c.axis.cross(helper).normalized();
    const Vec3 e2 = c.axis.cross(e1);
    const int nz = std::max(1, static_cast<int>(std::lround(c.length_m / s)));
    const double dz = c.length_m / nz;
    for (int iz = 0; iz < nz; ++iz) {
      const Vec3 centre = c.base + (iz + 0.5) * dz * c.axis;
      int rings = 0;
      for (int k = 0; k < layers; ++k) {
        const double rr = c.radius_m - (k + 0.5) * s;
        if (rr <= kMinRingRadiusSpacings * s) break;
        const int count =
            std::max(kMinRingDummies, static_cast<int>(std::lround(2 * M_PI * rr / s)));
        // rings of successive layers and heights turned by half a step against each other
        const double phase = 0.5 * ((k + iz) % 2);
        for (int q = 0; q < count; ++q) {
          const double ph = 2 * M_PI * (q + phase) / count;
          x_.push_back(centre + rr * (std::cos(ph) * e1 + std::sin(ph) * e2));
        }
        ++rings;
      }
      // the core left inside the rings gets the axis point if it holds half a dummy or more
      const double core = std::max(0.0, c.radius_m - rings * s);
      if (rings == 0 || M_PI * core * core >= kCoreAreaSpacings2 * s * s) x_.push_back(centre);
    }
  }
  // each dummy's normal is that of the nearest bar surface (side or end cap)
  n_.resize(x_.size());
  for (std::size_t i = 0; i < x_.size(); ++i) n_[i] = normal(x_[i]);
}

double Wall_Cylinders::barDistance(const Cylinder& c, const Vec3& x, Vec3* n) const {
  const Vec3 d = x - c.base;
  const double t = d.dot(c.axis);
  const Vec3 radial = d - t * c.axis;
  const double rho = radial.norm();
  const double dr = rho - c.radius_m;  // > 0 outside the side
  // an end that stands on another wall (a bar on the plate, a bar from side wall to side
  // wall) is no surface: the bar continues into that wall
  const double beyondBase = c.capped_base ? -t : -kFar,
               beyondEnd = c.capped_end ? t - c.length_m : -kFar;
  const double dt = std::max(beyondBase, beyondEnd);  // > 0 beyond a cap
  const Vec3 er = rho > kOnAxis_m ? Vec3(radial / rho) : Vec3(c.axis.unitOrthogonal());
  const Vec3 ea = beyondBase > beyondEnd ? Vec3(-c.axis) : c.axis;
  if (dr > 0 && dt > 0) {
    const double dist = std::hypot(dr, dt);
    if (n) *n = (dr * er + dt * ea) / dist;
    return dist;
  }
  if (dr > dt) {
    if (n) *n = er;
    return dr;
  }
  if (n) *n = ea;
  return dt;
}

double Wall_Cylinders::signedDistance(const Vec3& x) const {
  double best = kFar;
  for (const Cylinder& c : bars_) best = std::min(best, barDistance(c, x, nullptr));
  return best;
}

Vec3 Wall_Cylinders::normal(const Vec3& x) const {
  double best = kFar;
  Vec3 n = Vec3::UnitZ();
  for (const Cylinder& c : bars_) {
    Vec3 nc;
    const double d = barDistance(c, x, &nc);
    if (d < best) {
      best = d;
      n = nc;
    }
  }
  return n;
}

void Wall_Cylinders::appendDummies(const std::vector<Vec3>& /*fluidX*/, double /*support_m*/,
                                   int wallIndex, WallDummies& out) const {
  for (std::size_t i = 0; i < x_.size(); ++i) {
    out.x.push_back(x_[i]);
    out.v.emplace_back(Vec3::Zero());
    out.n.push_back(n_[i]);
    out.wall.push_back(wallIndex);
  }
}

}  // namespace sccmix::sim

#include "sim/Wall_Plate.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sccmix::sim {

namespace {
/// Start of the running minimum and maximum of the lattice columns (beyond any column index).
constexpr long kNoColumn = 1L << 40;
}  // namespace

void Wall_Plate::appendDummies(const std::vector<Vec3>& fluidX, double support_m, int wallIndex,
                               WallDummies& out) const {
  // Columns (i, j) of the lattice (i + 0.5) s that lie within one support of a fluid
  // particle close to the plate.
  const int R = static_cast<int>(std::ceil(support_m / s_));
  long imin = kNoColumn, imax = -kNoColumn, jmin = imin, jmax = imax;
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

}  // namespace sccmix::sim

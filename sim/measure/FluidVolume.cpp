#include "sim/measure/FluidVolume.h"

#include <algorithm>
#include <cmath>

#include "sim/Kernel_CubicSpline.h"

namespace sccmix::sim {

double fluidVolume_m3(const std::vector<Vec3>& fluid, double particleVolume_m3, double spacing_m,
                      const Domain& domain, const FluidVolumeSettings& settings) {
  if (fluid.empty()) return 0.0;
  const Kernel_CubicSpline kernel(settings.smoothing_fraction * spacing_m);
  const double support = kernel.support();
  const auto& walls = settings.walls;
  auto wallDistance = [&](const Vec3& p, std::size_t w) {
    return (p - walls[w].point).dot(walls[w].normal);
  };
  auto mirror = [&](const Vec3& p, std::size_t w) {
    return Vec3(p - 2.0 * wallDistance(p, w) * walls[w].normal);
  };
  // the fluid, its mirror images behind each wall and behind both walls of a corner
  std::vector<Vec3> x = fluid;
  Vec3 flo = fluid.front(), fhi = fluid.front();
  for (const Vec3& p : fluid) {
    flo = flo.cwiseMin(p);
    fhi = fhi.cwiseMax(p);
  }
  if (settings.mirror_at_walls) {
    for (const Vec3& p : fluid) {
      for (std::size_t w = 0; w < walls.size(); ++w) {
        if (wallDistance(p, w) >= support) continue;
        const Vec3 m = mirror(p, w);
        x.push_back(m);
        for (std::size_t u = w + 1; u < walls.size(); ++u)
          if (wallDistance(p, u) < support) x.push_back(mirror(m, u));
      }
    }
  }
  Vec3 lo = flo, hi = fhi;
  double edge[3];
  long count[3];
  for (int k = 0; k < 3; ++k) {
    const double e0 = settings.voxel_fraction * spacing_m;
    if (domain.periodic[k]) {
      const double len = domain.hi[k] - domain.lo[k];
      count[k] = std::max(1L, std::lround(len / e0));
      edge[k] = len / static_cast<double>(count[k]);
      lo[k] = domain.lo[k];
    } else {
      // the grid spans the fluid: mirror images only matter where they reach it
      lo[k] = flo[k] - support;
      hi[k] = fhi[k] + support;
      edge[k] = e0;
      count[k] = static_cast<long>(std::ceil((hi[k] - lo[k]) / e0)) + 1;
    }
  }
  std::vector<float> C(static_cast<std::size_t>(count[0] * count[1] * count[2]), 0.0f);
  auto index = [&](long i, long j, long k) {
    return static_cast<std::size_t>((k * count[1] + j) * count[0] + i);
  };
  long reach[3];
  for (int k = 0; k < 3; ++k) reach[k] = static_cast<long>(std::ceil(support / edge[k]));
  const double s2 = support * support;
  for (const Vec3& p : x) {
    long c[3];
    for (int k = 0; k < 3; ++k) c[k] = static_cast<long>(std::floor((p[k] - lo[k]) / edge[k]));
    for (long dk = -reach[2]; dk <= reach[2]; ++dk) {
      long kk = c[2] + dk;
      const double z = lo[2] + (static_cast<double>(kk) + 0.5) * edge[2] - p[2];
      if (domain.periodic[2])
        kk = ((kk % count[2]) + count[2]) % count[2];
      else if (kk < 0 || kk >= count[2])
        continue;
      for (long dj = -reach[1]; dj <= reach[1]; ++dj) {
        long jj = c[1] + dj;
        const double y = lo[1] + (static_cast<double>(jj) + 0.5) * edge[1] - p[1];
        if (domain.periodic[1])
          jj = ((jj % count[1]) + count[1]) % count[1];
        else if (jj < 0 || jj >= count[1])
          continue;
        const double yz2 = y * y + z * z;
        if (yz2 >= s2) continue;
        for (long di = -reach[0]; di <= reach[0]; ++di) {
          long ii = c[0] + di;
          const double xx = lo[0] + (static_cast<double>(ii) + 0.5) * edge[0] - p[0];
          const double r2 = xx * xx + yz2;
          if (r2 >= s2) continue;
          if (domain.periodic[0])
            ii = ((ii % count[0]) + count[0]) % count[0];
          else if (ii < 0 || ii >= count[0])
            continue;
          C[index(ii, jj, kk)] += static_cast<float>(particleVolume_m3 * kernel.W(std::sqrt(r2)));
        }
      }
    }
  }
  const double level = settings.level, ramp = settings.ramp;
  double inside = 0;
  for (long k = 0; k < count[2]; ++k) {
    for (long j = 0; j < count[1]; ++j) {
      for (long i = 0; i < count[0]; ++i) {
        const double c = C[index(i, j, k)];
        if (c <= 0) continue;
        if (!walls.empty()) {
          const Vec3 centre = lo + Vec3((static_cast<double>(i) + 0.5) * edge[0],
                                        (static_cast<double>(j) + 0.5) * edge[1],
                                        (static_cast<double>(k) + 0.5) * edge[2]);
          bool fluidSide = true;
          for (std::size_t w = 0; w < walls.size() && fluidSide; ++w)
            fluidSide = wallDistance(centre, w) >= 0;
          if (!fluidSide) continue;
        }
        if (ramp > 0)
          inside += std::clamp((c - level) / (2 * ramp) + 0.5, 0.0, 1.0);
        else
          inside += c >= level ? 1.0 : 0.0;
      }
    }
  }
  return inside * edge[0] * edge[1] * edge[2];
}

}  // namespace sccmix::sim

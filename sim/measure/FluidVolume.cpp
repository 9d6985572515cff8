#include "sim/measure/FluidVolume.h"

#include <algorithm>
#include <cmath>

#include "sim/Kernel_CubicSpline.h"

namespace sccmix::sim {

double fluidVolume_m3(const std::vector<Vec3>& x, double particleVolume_m3, double spacing_m,
                      const Domain& domain, const FluidVolumeSettings& settings) {
  if (x.empty()) return 0.0;
  const Kernel_CubicSpline kernel(settings.smoothing_fraction * spacing_m);
  const double support = kernel.support();
  Vec3 lo = x.front(), hi = x.front();
  for (const Vec3& p : x) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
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
      lo[k] -= support;
      hi[k] += support;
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
      if (domain.periodic[2]) kk = ((kk % count[2]) + count[2]) % count[2];
      else if (kk < 0 || kk >= count[2]) continue;
      for (long dj = -reach[1]; dj <= reach[1]; ++dj) {
        long jj = c[1] + dj;
        const double y = lo[1] + (static_cast<double>(jj) + 0.5) * edge[1] - p[1];
        if (domain.periodic[1]) jj = ((jj % count[1]) + count[1]) % count[1];
        else if (jj < 0 || jj >= count[1]) continue;
        const double yz2 = y * y + z * z;
        if (yz2 >= s2) continue;
        for (long di = -reach[0]; di <= reach[0]; ++di) {
          long ii = c[0] + di;
          const double xx = lo[0] + (static_cast<double>(ii) + 0.5) * edge[0] - p[0];
          const double r2 = xx * xx + yz2;
          if (r2 >= s2) continue;
          if (domain.periodic[0]) ii = ((ii % count[0]) + count[0]) % count[0];
          else if (ii < 0 || ii >= count[0]) continue;
          C[index(ii, jj, kk)] += static_cast<float>(particleVolume_m3 * kernel.W(std::sqrt(r2)));
        }
      }
    }
  }
  const float threshold = static_cast<float>(settings.level);
  const long inside = std::count_if(C.begin(), C.end(), [&](float c) { return c >= threshold; });
  return static_cast<double>(inside) * edge[0] * edge[1] * edge[2];
}

}  // namespace sccmix::sim

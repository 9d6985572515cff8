#include "sim/measure/Connectivity.h"

#include "sim/Kernel_CubicSpline.h"
#include "sim/NeighbourGrid.h"

namespace sccmix::sim {

std::vector<std::uint8_t> reachableFrom(const std::vector<Vec3>& x, double link_m,
                                        const std::vector<std::uint8_t>& seeds,
                                        const std::vector<std::uint8_t>& allowed) {
  const int n = static_cast<int>(x.size());
  std::vector<std::uint8_t> reached(x.size(), 0);
  if (n == 0) return reached;
  // the grid's neighbour lists hold the points within the kernel support 2h = link_m
  const Kernel_CubicSpline kernel(0.5 * link_m);
  NeighbourGrid grid;
  grid.build(x, kernel.support(), Domain{});
  NeighbourLists nl;
  grid.findNeighbours(x, n, n, kernel, nl);
  std::vector<int> front;
  for (int a = 0; a < n; ++a) {
    if (seeds[static_cast<std::size_t>(a)] && allowed[static_cast<std::size_t>(a)]) {
      reached[static_cast<std::size_t>(a)] = 1;
      front.push_back(a);
    }
  }
  while (!front.empty()) {
    const int a = front.back();
    front.pop_back();
    const int* jn = nl.index(a);
    for (int k = 0; k < nl.count[static_cast<std::size_t>(a)]; ++k) {
      const std::size_t b = static_cast<std::size_t>(jn[k]);
      if (reached[b] || !allowed[b]) continue;
      reached[b] = 1;
      front.push_back(jn[k]);
    }
  }
  return reached;
}

std::vector<std::uint8_t> notConnectedToGround(const std::vector<Vec3>& x, double link_m,
                                               double ground_z_m) {
  std::vector<std::uint8_t> ground(x.size(), 0), all(x.size(), 1);
  for (std::size_t i = 0; i < x.size(); ++i) ground[i] = x[i].z() < ground_z_m ? 1 : 0;
  std::vector<std::uint8_t> loose = reachableFrom(x, link_m, ground, all);
  for (auto& r : loose) r = r ? 0 : 1;
  return loose;
}

}  // namespace sccmix::sim

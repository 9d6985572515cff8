// Cell-list neighbour search, parallelised with OpenMP.
//
// References:
//   Ihmsen M., Akinci N., Becker M., Teschner M. (2011) A parallel SPH implementation on
//   multi-core CPUs. Computer Graphics Forum 30(1), 99-112 (cell lists, sorted particles).
#pragma once

#include <vector>

#include "sim/Kernel_CubicSpline.h"
#include "sim/Types.h"

namespace sccmix::sim {

/// One neighbour b of particle a, with everything the operators need, computed once
/// per step and reused by every operator.
/// 28 bytes: every operator streams these lists, so the gradient is stored as one scalar
/// (grad_a W_ab = G r_ab, parallel to r_ab) rather than as a second vector.
struct Pair {
  int j;             ///< index of b in the combined (fluid, then wall) array
  float W;           ///< W(r_ab)
  float F;           ///< (r_ab . grad_a W_ab) / (r_ab^2 + 0.01 h^2)  (<= 0), for Laplacians
  float G;           ///< -W'(r) / r: grad_a W_ab = G r_ab
  float rx, ry, rz;  ///< r_ab = x_b - x_a (minimum image)
  Vec3 r() const { return Vec3(rx, ry, rz); }
  /// grad_a W_ab = (x_a - x_b) W'(r) / r
  Vec3 grad() const {
    return Vec3(static_cast<double>(G) * rx, static_cast<double>(G) * ry,
                static_cast<double>(G) * rz);
  }
};

/// Neighbour lists of the query particles (the fluid): fixed stride per particle,
/// fluid neighbours first (countFluid[a] of them), then wall neighbours, count[a] in all.
struct NeighbourLists {
  int stride = 0;
  std::vector<int> count;
  std::vector<int> countFluid;
  std::vector<Pair> pairs;

  const Pair* begin(int a) const {
    return pairs.data() + static_cast<std::size_t>(a) * static_cast<std::size_t>(stride);
  }
  std::size_t totalPairs() const {
    std::size_t n = 0;
    for (int c : count) n += static_cast<std::size_t>(c);
    return n;
  }
};

/// Uniform cell grid (cell size >= kernel support), counting sort of the particles by
/// cell, then a 27-cell search per query particle.
class NeighbourGrid {
 public:
  /// Sorts all points into cells of size >= cell_m. Periodic axes span the domain.
  void build(const std::vector<Vec3>& x, double cell_m, const Domain& domain);

  /// Neighbours (within the kernel support, self excluded) of points [0, nQuery) among
  /// all points; points with index < nFluid are fluid, the rest wall.
  void findNeighbours(const std::vector<Vec3>& x, int nQuery, int nFluid,
                      const Kernel_CubicSpline& kernel, NeighbourLists& out) const;

  /// Cell key of a point (for reordering particles in cell order).
  long cellKey(const Vec3& x) const;

  /// The points' indices in cell order (the last build()): cell c holds a contiguous run.
  const std::vector<int>& sortedIndex() const { return sorted_; }

 private:
  /// Per-thread state of findNeighbours (defined in NeighbourGrid.cpp).
  struct Candidates;
  void cellCoords(const Vec3& x, int c[3]) const;
  /// Whether cell `cell` holds a query particle (index < nQuery).
  bool holdsQuery(long cell, int nQuery) const;
  /// Candidate gathering: the particles of the 27 cells around `cell`, in a fixed order,
  /// their positions relative to the cell's first particle.
  void gatherCandidates(long cell, Candidates& c) const;
  /// Support test of the query particle at da (relative to the cell's first particle):
  /// squared distances to all candidates, then the candidates within the support (a float
  /// pre-test with slack) compacted into c.hits, in candidate order. Returns their number.
  int supportTest(const Vec3& da, Candidates& c) const;
  /// Pairs of query particle a with the first nh hits, fluid neighbours to dst[0, nf), wall
  /// neighbours after them (if all fit in the stride). Returns the number of neighbours.
  int storePairs(int a, const Vec3& da, int nh, int stride, Pair* dst, Candidates& c,
                 int& nf) const;
  Domain domain_;
  Vec3 origin_ = Vec3::Zero();
  double cell_[3] = {1, 1, 1};
  int dims_[3] = {1, 1, 1};
  std::vector<int> cellStart_;
  std::vector<int> sorted_;
  std::vector<Vec3> sortedX_;  // positions in cell order (contiguous per cell)
  bool anyPeriodic_ = false;
  float periodF_[3] = {0, 0, 0};  // period of each axis (0: not periodic), float
  float halfF_[3] = {0, 0, 0};    // half the period (beyond any distance: not periodic)
};

/// Brute-force neighbour search, O(N^2): reference for tests. Returns, for each query
/// point, the sorted indices of all points within radius (self excluded).
std::vector<std::vector<int>> bruteForceNeighbours(const std::vector<Vec3>& x, int nQuery,
                                                   double radius_m, const Domain& domain);

}  // namespace sccmix::sim

// Cell-list neighbour search, parallelised with OpenMP.
//
// References:
//   Ihmsen M., Akinci N., Becker M., Teschner M. (2011) A parallel SPH implementation on
//   multi-core CPUs. Computer Graphics Forum 30(1), 99-112 (cell lists, sorted particles).
#pragma once

#include <cstdint>
#include <vector>

#include "sim/Kernel_CubicSpline.h"
#include "sim/Types.h"

namespace sccmix::sim {

/// The kernel values of one neighbour b of particle a, computed once per step and reused by
/// every operator. 8 bytes: every operator streams these lists. The gradient is one scalar
/// (grad_a W_ab = G r_ab, parallel to r_ab); the offset r_ab comes from the positions
/// (NeighbourRow). The index of b and the Laplacian weight F are kept in arrays of their own
/// (NeighbourLists::j, NeighbourLists::F), which the solvers' matrices read as their column
/// indices and their off-diagonal entries.
struct Pair {
  float W;  ///< W(r_ab)
  float G;  ///< -W'(r) / r: grad_a W_ab = G r_ab
};

/// The neighbours of one particle a: entry k is neighbour j(k), fluid for k < fluid().
class NeighbourRow {
 public:
  NeighbourRow(const Pair* p, const int* j, const float* F, int count, int countFluid,
               const Vec3* x, const Vec3& xa, const Domain* periodic)
      : p_(p), j_(j), F_(F), n_(count), nf_(countFluid), x_(x), xa_(xa), periodic_(periodic) {}
  int size() const { return n_; }
  int fluid() const { return nf_; }
  int j(int k) const { return j_[k]; }
  double W(int k) const { return p_[k].W; }
  /// r_ab = x_b - x_a (minimum image)
  Vec3 r(int k) const {
    const Vec3 d = x_[j_[k]] - xa_;
    return periodic_ ? periodic_->minimumImage(d) : d;
  }
  /// grad_a W_ab = (x_a - x_b) W'(r) / r, from r_ab
  Vec3 grad(const Vec3& r, int k) const { return static_cast<double>(p_[k].G) * r; }
  Vec3 grad(int k) const { return grad(r(k), k); }
  /// (r_ab . grad_a W_ab) / (r_ab^2 + eta^2) (<= 0), the weight of the Laplacians
  /// (Morris et al. 1997; eta^2 = 0.01 h^2).
  double F(int k) const { return F_[k]; }

 private:
  const Pair* p_;
  const int* j_;
  const float* F_;
  int n_, nf_;
  const Vec3* x_;
  Vec3 xa_;
  const Domain* periodic_;
};

/// Neighbour lists of the query particles (the fluid) in compressed rows: the neighbours of a
/// are entries [start[a], start[a] + count[a]), fluid neighbours first (countFluid[a] of them),
/// then wall neighbours; a row may hold a few unused entries after them. The positions of the
/// search stay the lists' positions (x, by index; they must outlive the lists' use).
struct NeighbourLists {
  /// Row a starts at start[a]; start[n] ends the rows as laid out (rows moved beyond it
  /// by the search are addressed by their start alone).
  std::vector<std::size_t> start;
  std::vector<int> count;
  std::vector<int> countFluid;
  std::vector<int> j;       ///< index of b in the combined (fluid, then wall) array
  std::vector<Pair> pairs;  ///< kernel values of each entry
  std::vector<float> F;     ///< Laplacian weight of each entry (NeighbourRow::F), 1/m^5
  const Vec3* x = nullptr;  ///< positions of the search (fluid, then wall)
  Domain domain;            ///< its periodic axes
  bool periodic = false;    ///< whether any axis is periodic
  bool recounted = false;   ///< the last search counted first (no last counts)
  long movedRows = 0;       ///< rows of the last search moved to the end (too short)

  NeighbourRow row(int a) const {
    const std::size_t ia = static_cast<std::size_t>(a);
    return NeighbourRow(pairs.data() + start[ia], j.data() + start[ia], F.data() + start[ia],
                        count[ia], countFluid[ia], x, x[ia], periodic ? &domain : nullptr);
  }
  const int* index(int a) const { return j.data() + start[static_cast<std::size_t>(a)]; }
  std::size_t totalPairs() const {
    std::size_t t = 0;
    for (int c : count) t += static_cast<std::size_t>(c);
    return t;
  }
  /// Entries of the rows (used or not): the size of arrays laid out as the rows.
  std::size_t entries() const { return j.size(); }
};

/// Uniform cell grid (cell size >= kernel support), counting sort of the particles by
/// cell, then a 27-cell search per query particle.
class NeighbourGrid {
 public:
  /// Sorts all points into cells of size >= cell_m. Periodic axes span the domain.
  void build(const std::vector<Vec3>& x, double cell_m, const Domain& domain);

  /// Neighbours (within the kernel support, self excluded) of points [0, nQuery) among
  /// all points; points with index < nFluid are fluid, the rest wall. x: the points of the
  /// last build(), which the lists keep pointing to for their offsets.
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
  /// Whether cell `cell` holds a query particle (index < nQuery, and only[a] if only is set).
  bool holdsQuery(long cell, int nQuery, const std::uint8_t* only = nullptr) const;
  /// Candidate gathering: the particles of the 27 cells around `cell`, in a fixed order,
  /// their positions relative to the cell's first particle.
  void gatherCandidates(long cell, Candidates& c) const;
  /// Support test of the query particle at da (relative to the cell's first particle):
  /// squared distances to all candidates, then the candidates within the support (a float
  /// pre-test with slack) compacted into c.hits, in candidate order. Returns their number.
  int supportTest(const Vec3& da, Candidates& c) const;
  /// The exact test of hit h of query particle a (at da): whether it is a neighbour, with
  /// r_ab in d and r_ab^2 in r2.
  bool exactNeighbour(int a, const Vec3& da, int h, const Candidates& c, Vec3& d, double& r2) const;
  /// Counts the neighbours of a among its first nh hits: fluid in nf, wall in nw.
  void countPairs(int a, const Vec3& da, int nh, const Candidates& c, int& nf, int& nw) const;
  /// Stores the pairs of a among its first nh hits into a row of `capacity` entries: fluid
  /// neighbours to [0, nf), wall neighbours after them. Returns their number (if more than
  /// the capacity, the row is incomplete).
  int storePairs(int a, const Vec3& da, int nh, int capacity, int* jdst, Pair* dst, float* fdst,
                 Candidates& c, int& nf) const;
  /// Rows of length[a] + the slack each.
  static void layRows(const std::vector<int>& length, NeighbourLists& out);
  /// The pass into the laid-out rows (counts included); the rows too short are moved to the
  /// end of the arrays and filled again.
  void fillRows(int nQuery, int nFluid, const Kernel_CubicSpline& kernel,
                NeighbourLists& out) const;
  /// Calls visit(a, da, nh, c) for every query particle a < nQuery (with only[a] if only is
  /// set) after its support test, cell by cell in parallel (each particle once, by one thread).
  template <class Visit>
  void forEachQuery(int nQuery, int nFluid, const Kernel_CubicSpline& kernel,
                    const std::uint8_t* only, Visit&& visit) const;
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

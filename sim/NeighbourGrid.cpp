#include "sim/NeighbourGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sccmix::sim {

namespace {
/// Margin of the grid's origin below the lowest point on an open axis, m.
constexpr double kOriginMargin_m = 1e-9;
/// Most cells of a grid (a guard against a runaway particle spreading the grid).
constexpr long kMaxCells = 200'000'000L;
/// Entries a row holds beyond the count it is laid out for (the last search's): room for the
/// neighbours a particle gains in a step, so that the search takes one pass, not two.
constexpr int kRowSlack = 4;
/// Room reserved beyond the laid-out rows for the rows moved to the end: 1/kGrowthRoomDivisor
/// of the entries plus kGrowthRoomMin (so that moving them seldom reallocates the arrays).
constexpr std::size_t kGrowthRoomDivisor = 64;
constexpr std::size_t kGrowthRoomMin = 4096;
/// Cells per dynamically scheduled chunk of the search.
constexpr int kCellChunk = 64;
/// Relative slack of the float pre-test r^2 < support^2: no pair within the support is
/// lost to float rounding (the exact test in double follows).
constexpr float kSupportSlack = 1.0001f;
/// eta^2 = kLaplacianEta h^2 in the denominator r^2 + eta^2 of NeighbourLists::F (Morris et al.
/// 1997: keeps it finite as r -> 0).
constexpr double kLaplacianEta = 0.01;
/// Half period of an axis that is not periodic (beyond any distance: no wrap).
constexpr float kNoWrap = 1e30f;
}  // namespace

/// Per-thread state of findNeighbours: the search's constants, the candidates of the
/// current cell and the buffers of the support test.
struct NeighbourGrid::Candidates {
  const Kernel_CubicSpline* kernel = nullptr;
  double support = 0;             ///< kernel support, m
  double eta2 = 0;                ///< kLaplacianEta h^2, m^2
  float support2f = 0;            ///< support^2 with kSupportSlack, float
  int nFluid = 0;                 ///< points with a smaller index are fluid, the others wall
  Vec3 ref = Vec3::Zero();        ///< the cell's first particle: origin of the relative positions
  std::vector<float> cx, cy, cz;  ///< positions relative to ref, float
  std::vector<int> cidx;          ///< indices
  std::vector<Vec3> cpos;         ///< positions relative to ref
  std::vector<float> r2c;         ///< squared distance of each candidate to the query point
  std::vector<int> hits;          ///< candidates within the support
  std::vector<int> wallJ;         ///< the query point's wall neighbours (stored after the fluid)
  std::vector<Pair> wallPair;
  std::vector<float> wallF;
};

void NeighbourGrid::cellCoords(const Vec3& x, int c[3]) const {
  for (int k = 0; k < 3; ++k) {
    int ci = static_cast<int>(std::floor((x[k] - origin_[k]) / cell_[k]));
    if (domain_.periodic[k]) {
      ci %= dims_[k];
      if (ci < 0) ci += dims_[k];
    } else {
      ci = std::clamp(ci, 0, dims_[k] - 1);
    }
    c[k] = ci;
  }
}

long NeighbourGrid::cellKey(const Vec3& x) const {
  int c[3];
  cellCoords(x, c);
  return (static_cast<long>(c[2]) * dims_[1] + c[1]) * dims_[0] + c[0];
}

void NeighbourGrid::build(const std::vector<Vec3>& x, double cell_m, const Domain& domain) {
  domain_ = domain;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::max());
  for (const Vec3& p : x) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (x.empty()) lo = hi = Vec3::Zero();
  for (int k = 0; k < 3; ++k) {
    if (domain.periodic[k]) {
      const double len = domain.hi[k] - domain.lo[k];
      dims_[k] = static_cast<int>(std::floor(len / cell_m));
      if (dims_[k] < 3) throw std::invalid_argument("periodic axis shorter than 3 kernel supports");
      cell_[k] = len / dims_[k];
      origin_[k] = domain.lo[k];
    } else {
      cell_[k] = cell_m;
      origin_[k] = lo[k] - kOriginMargin_m;
      dims_[k] = std::max(1, static_cast<int>(std::floor((hi[k] - origin_[k]) / cell_m)) + 1);
    }
    periodF_[k] = domain.periodic[k] ? static_cast<float>(domain.hi[k] - domain.lo[k]) : 0.0f;
    halfF_[k] = domain.periodic[k] ? 0.5f * periodF_[k] : kNoWrap;
  }
  const long ncell = static_cast<long>(dims_[0]) * dims_[1] * dims_[2];
  if (ncell > kMaxCells) throw std::runtime_error("neighbour grid too large");
  cellStart_.assign(static_cast<std::size_t>(ncell) + 1, 0);
  std::vector<int> key(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    key[i] = static_cast<int>(cellKey(x[i]));
    ++cellStart_[static_cast<std::size_t>(key[i]) + 1];
  }
  for (long c = 0; c < ncell; ++c)
    cellStart_[static_cast<std::size_t>(c + 1)] += cellStart_[static_cast<std::size_t>(c)];
  sorted_.resize(x.size());
  std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < x.size(); ++i)
    sorted_[static_cast<std::size_t>(fill[static_cast<std::size_t>(key[i])]++)] =
        static_cast<int>(i);
  sortedX_.resize(x.size());
  for (std::size_t s = 0; s < x.size(); ++s) sortedX_[s] = x[static_cast<std::size_t>(sorted_[s])];
  anyPeriodic_ = domain.periodic[0] || domain.periodic[1] || domain.periodic[2];
}

bool NeighbourGrid::holdsQuery(long cell, int nQuery, const std::uint8_t* only) const {
  const int s0 = cellStart_[static_cast<std::size_t>(cell)];
  const int s1 = cellStart_[static_cast<std::size_t>(cell) + 1];
  for (int s = s0; s < s1; ++s) {
    const int a = sorted_[static_cast<std::size_t>(s)];
    if (a < nQuery && (!only || only[a])) return true;
  }
  return false;
}

void NeighbourGrid::gatherCandidates(long cell, Candidates& c) const {
  const int cc[3] = {static_cast<int>(cell % dims_[0]),
                     static_cast<int>((cell / dims_[0]) % dims_[1]),
                     static_cast<int>(cell / (static_cast<long>(dims_[0]) * dims_[1]))};
  c.ref = sortedX_[static_cast<std::size_t>(cellStart_[static_cast<std::size_t>(cell)])];
  c.cx.clear();
  c.cy.clear();
  c.cz.clear();
  c.cidx.clear();
  c.cpos.clear();
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    if (domain_.periodic[k]) {
      lo[k] = cc[k] - 1;
      hi[k] = cc[k] + 1;
    } else {
      lo[k] = std::max(0, cc[k] - 1);
      hi[k] = std::min(dims_[k] - 1, cc[k] + 1);
    }
  }
  const std::size_t d0 = static_cast<std::size_t>(dims_[0]);
  const std::size_t d1 = static_cast<std::size_t>(dims_[1]);
  for (int kz = lo[2]; kz <= hi[2]; ++kz) {
    const std::size_t zz = static_cast<std::size_t>((kz + dims_[2]) % dims_[2]);
    for (int ky = lo[1]; ky <= hi[1]; ++ky) {
      const std::size_t yy = static_cast<std::size_t>((ky + dims_[1]) % dims_[1]);
      for (int kx = lo[0]; kx <= hi[0]; ++kx) {
        const std::size_t xx = static_cast<std::size_t>((kx + dims_[0]) % dims_[0]);
        const std::size_t nc = (zz * d1 + yy) * d0 + xx;
        for (int s = cellStart_[nc]; s < cellStart_[nc + 1]; ++s) {
          Vec3 d = sortedX_[static_cast<std::size_t>(s)] - c.ref;
          if (anyPeriodic_) d = domain_.minimumImage(d);  // once per candidate and cell
          c.cx.push_back(static_cast<float>(d[0]));
          c.cy.push_back(static_cast<float>(d[1]));
          c.cz.push_back(static_cast<float>(d[2]));
          c.cidx.push_back(sorted_[static_cast<std::size_t>(s)]);
          c.cpos.push_back(d);
        }
      }
    }
  }
  c.r2c.resize(c.cidx.size());
  c.hits.resize(c.cidx.size());
}

int NeighbourGrid::supportTest(const Vec3& da, Candidates& c) const {
  const int nc = static_cast<int>(c.cidx.size());
  const float ax = static_cast<float>(da[0]), ay = static_cast<float>(da[1]),
              az = static_cast<float>(da[2]);
  // distances to all candidates first (a branch-free loop the compiler vectorises),
  // then the few within the support
  const float* px = c.cx.data();
  const float* py = c.cy.data();
  const float* pz = c.cz.data();
  float* pr = c.r2c.data();
  if (anyPeriodic_) {
    auto wrapf = [&](float e, int k) {
      if (e > halfF_[k]) return e - periodF_[k];
      if (e < -halfF_[k]) return e + periodF_[k];
      return e;
    };
    for (int q = 0; q < nc; ++q) {
      const float ex = wrapf(px[q] - ax, 0);
      const float ey = wrapf(py[q] - ay, 1);
      const float ez = wrapf(pz[q] - az, 2);
      pr[q] = ex * ex + ey * ey + ez * ez;
    }
  } else {
#pragma omp simd
    for (int q = 0; q < nc; ++q) {
      const float ex = px[q] - ax, ey = py[q] - ay, ez = pz[q] - az;
      pr[q] = ex * ex + ey * ey + ez * ez;
    }
  }
  // the candidates within the support, compacted without a branch (about one in six
  // is a neighbour, a branch on it mispredicted at every neighbour)
  int nh = 0;
  int* ph = c.hits.data();
  for (int q = 0; q < nc; ++q) {
    ph[nh] = q;
    nh += pr[q] < c.support2f ? 1 : 0;
  }
  return nh;
}

bool NeighbourGrid::exactNeighbour(int a, const Vec3& da, int h, const Candidates& c, Vec3& d,
                                   double& r2) const {
  const int q = c.hits[static_cast<std::size_t>(h)];
  if (c.cidx[static_cast<std::size_t>(q)] == a) return false;
  d = c.cpos[static_cast<std::size_t>(q)] - da;
  if (anyPeriodic_) {
    for (int k = 0; k < 3; ++k) {
      if (!domain_.periodic[k]) continue;
      const double L = domain_.hi[k] - domain_.lo[k];
      if (d[k] > 0.5 * L)
        d[k] -= L;
      else if (d[k] < -0.5 * L)
        d[k] += L;
    }
  }
  r2 = d.squaredNorm();
  return r2 < c.support * c.support;
}

void NeighbourGrid::countPairs(int a, const Vec3& da, int nh, const Candidates& c, int& nf,
                               int& nw) const {
  nf = nw = 0;
  Vec3 d;
  double r2 = 0;
  for (int h = 0; h < nh; ++h) {
    if (!exactNeighbour(a, da, h, c, d, r2)) continue;
    if (c.cidx[static_cast<std::size_t>(c.hits[static_cast<std::size_t>(h)])] < c.nFluid)
      ++nf;
    else
      ++nw;
  }
}

int NeighbourGrid::storePairs(int a, const Vec3& da, int nh, int capacity, int* jdst, Pair* dst,
                              float* fdst, Candidates& c, int& nf) const {
  const Kernel_CubicSpline& kernel = *c.kernel;
  nf = 0;
  int nw = 0;
  Vec3 d;
  double r2 = 0;
  for (int h = 0; h < nh; ++h) {
    if (!exactNeighbour(a, da, h, c, d, r2)) continue;
    const int b = c.cidx[static_cast<std::size_t>(c.hits[static_cast<std::size_t>(h)])];
    // fluid neighbours in place, wall neighbours in the thread's buffer (stored after them)
    const bool fluid = b < c.nFluid;
    const int k = fluid ? nf++ : nw++;
    if (fluid && k >= capacity) continue;  // counted only: the row is too short
    if (!fluid && static_cast<std::size_t>(k) >= c.wallJ.size()) {
      c.wallJ.resize(static_cast<std::size_t>(k) + 1);
      c.wallPair.resize(static_cast<std::size_t>(k) + 1);
      c.wallF.resize(static_cast<std::size_t>(k) + 1);
    }
    int& jk = fluid ? jdst[k] : c.wallJ[static_cast<std::size_t>(k)];
    Pair& pr = fluid ? dst[k] : c.wallPair[static_cast<std::size_t>(k)];
    float& fk = fluid ? fdst[k] : c.wallF[static_cast<std::size_t>(k)];
    const double r = std::sqrt(r2);
    const double dw = kernel.dWdr(r);
    jk = b;
    pr.W = static_cast<float>(kernel.W(r));
    // grad_a W_ab = (x_a - x_b)/r dW/dr = -d/r dW/dr
    pr.G = static_cast<float>(r > 0 ? -dw / r : 0.0);
    // r_ab . grad_a W_ab = r dW/dr
    fk = static_cast<float>(r * dw / (r2 + c.eta2));
  }
  // the order is deterministic: cells and their contents are scanned in a fixed order
  if (nf + nw <= capacity) {
    std::copy_n(c.wallJ.begin(), nw, jdst + nf);
    std::copy_n(c.wallPair.begin(), nw, dst + nf);
    std::copy_n(c.wallF.begin(), nw, fdst + nf);
  }
  return nf + nw;
}

template <class Visit>
void NeighbourGrid::forEachQuery(int nQuery, int nFluid, const Kernel_CubicSpline& kernel,
                                 const std::uint8_t* only, Visit&& visit) const {
  const long ncell = static_cast<long>(dims_[0]) * dims_[1] * dims_[2];
#pragma omp parallel
  {
    Candidates c;
    c.kernel = &kernel;
    c.support = kernel.support();
    c.eta2 = kLaplacianEta * kernel.h() * kernel.h();
    c.support2f = static_cast<float>(c.support * c.support) * kSupportSlack;
    c.nFluid = nFluid;
#pragma omp for schedule(dynamic, kCellChunk)
    for (long cell = 0; cell < ncell; ++cell) {
      if (!holdsQuery(cell, nQuery, only)) continue;
      gatherCandidates(cell, c);
      const int s1 = cellStart_[static_cast<std::size_t>(cell) + 1];
      for (int s = cellStart_[static_cast<std::size_t>(cell)]; s < s1; ++s) {
        const int a = sorted_[static_cast<std::size_t>(s)];
        if (a >= nQuery || (only && !only[a])) continue;
        Vec3 da = sortedX_[static_cast<std::size_t>(s)] - c.ref;
        if (anyPeriodic_) da = domain_.minimumImage(da);
        const int nh = supportTest(da, c);
        visit(a, da, nh, c);
      }
    }
  }
}

void NeighbourGrid::layRows(const std::vector<int>& length, NeighbourLists& out) {
  const std::size_t n = length.size();
  out.start.resize(n + 1);
  out.start[0] = 0;
  for (std::size_t a = 0; a < n; ++a)
    out.start[a + 1] = out.start[a] + static_cast<std::size_t>(length[a] + kRowSlack);
  // room for the rows that grow beyond their slack, moved to the end (fillRows)
  const std::size_t room = out.start[n] + out.start[n] / kGrowthRoomDivisor + kGrowthRoomMin;
  out.j.reserve(room);
  out.pairs.reserve(room);
  out.F.reserve(room);
  out.j.resize(out.start[n]);
  out.pairs.resize(out.start[n]);
  out.F.resize(out.start[n]);
}

void NeighbourGrid::fillRows(int nQuery, int nFluid, const Kernel_CubicSpline& kernel,
                             NeighbourLists& out) const {
  const std::size_t n = static_cast<std::size_t>(nQuery);
  std::vector<std::uint8_t> tooShort(n, 0);
  int anyShort = 0;
  auto fill = [&](int a, const Vec3& da, int nh, Candidates& c) {
    const std::size_t ia = static_cast<std::size_t>(a);
    const std::size_t s0 = out.start[ia];
    const int capacity = static_cast<int>(out.start[ia + 1] - s0);
    int nf = 0;
    const int total = storePairs(a, da, nh, capacity, out.j.data() + s0, out.pairs.data() + s0,
                                 out.F.data() + s0, c, nf);
    out.count[ia] = total;
    out.countFluid[ia] = nf;
    if (total > capacity) {
      tooShort[ia] = 1;
#pragma omp atomic write
      anyShort = 1;
    }
  };
  forEachQuery(nQuery, nFluid, kernel, nullptr, fill);
  if (!anyShort) return;
  // A row too short moves to the end of the arrays with its counted length plus the slack,
  // and its particle is searched again. The rows stay addressed by start[a] (start[a + 1] is
  // then no row's end: the rows are start[a] + [0, count[a])).
  std::size_t end = out.j.size();
  std::vector<std::size_t> moved(n, 0);
  for (std::size_t a = 0; a < n; ++a) {
    if (!tooShort[a]) continue;
    moved[a] = end;
    end += static_cast<std::size_t>(out.count[a] + kRowSlack);
  }
  out.j.resize(end);
  out.pairs.resize(end);
  out.F.resize(end);
  forEachQuery(nQuery, nFluid, kernel, tooShort.data(),
               [&](int a, const Vec3& da, int nh, Candidates& c) {
                 const std::size_t ia = static_cast<std::size_t>(a);
                 const std::size_t s0 = moved[ia];
                 int nf = 0;
                 storePairs(a, da, nh, out.count[ia] + kRowSlack, out.j.data() + s0,
                            out.pairs.data() + s0, out.F.data() + s0, c, nf);
               });
  for (std::size_t a = 0; a < n; ++a)
    if (tooShort[a]) out.start[a] = moved[a];
  out.movedRows = static_cast<long>(std::count(tooShort.begin(), tooShort.end(), 1));
}

void NeighbourGrid::findNeighbours(const std::vector<Vec3>& x, int nQuery, int nFluid,
                                   const Kernel_CubicSpline& kernel, NeighbourLists& out) const {
  const std::size_t n = static_cast<std::size_t>(nQuery);
  out.x = x.data();
  out.domain = domain_;
  out.periodic = anyPeriodic_;
  out.movedRows = 0;
  // One pass into rows as long as the last search's counts (of the same particles, e.g. the
  // last step's) plus kRowSlack, the few rows that are too short then moved and filled again;
  // with no last counts, a counting pass first.
  out.recounted = out.count.size() != n;
  if (out.recounted) {
    out.count.assign(n, 0);
    out.countFluid.assign(n, 0);
    forEachQuery(nQuery, nFluid, kernel, nullptr,
                 [&](int a, const Vec3& da, int nh, const Candidates& c) {
                   int nf = 0, nw = 0;
                   countPairs(a, da, nh, c, nf, nw);
                   out.count[static_cast<std::size_t>(a)] = nf + nw;
                   out.countFluid[static_cast<std::size_t>(a)] = nf;
                 });
  }
  layRows(out.count, out);
  fillRows(nQuery, nFluid, kernel, out);
}

std::vector<std::vector<int>> bruteForceNeighbours(const std::vector<Vec3>& x, int nQuery,
                                                   double radius_m, const Domain& domain) {
  std::vector<std::vector<int>> out(static_cast<std::size_t>(nQuery));
  const double r2max = radius_m * radius_m;
  for (int a = 0; a < nQuery; ++a) {
    for (std::size_t b = 0; b < x.size(); ++b) {
      if (static_cast<int>(b) == a) continue;
      const Vec3 d = domain.minimumImage(x[b] - x[static_cast<std::size_t>(a)]);
      if (d.squaredNorm() < r2max) out[static_cast<std::size_t>(a)].push_back(static_cast<int>(b));
    }
  }
  return out;
}

}  // namespace sccmix::sim

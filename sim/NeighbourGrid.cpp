#include "sim/NeighbourGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sccmix::sim {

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
      origin_[k] = lo[k] - 1e-9;
      dims_[k] = std::max(1, static_cast<int>(std::floor((hi[k] - origin_[k]) / cell_m)) + 1);
    }
  }
  const long ncell = static_cast<long>(dims_[0]) * dims_[1] * dims_[2];
  if (ncell > 200'000'000L) throw std::runtime_error("neighbour grid too large");
  cellStart_.assign(static_cast<std::size_t>(ncell) + 1, 0);
  std::vector<int> key(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    key[i] = static_cast<int>(cellKey(x[i]));
    ++cellStart_[static_cast<std::size_t>(key[i]) + 1];
  }
  for (long c = 0; c < ncell; ++c) cellStart_[static_cast<std::size_t>(c + 1)] += cellStart_[static_cast<std::size_t>(c)];
  sorted_.resize(x.size());
  std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < x.size(); ++i) sorted_[static_cast<std::size_t>(fill[static_cast<std::size_t>(key[i])]++)] = static_cast<int>(i);
  sortedX_.resize(x.size());
  for (std::size_t s = 0; s < x.size(); ++s) sortedX_[s] = x[static_cast<std::size_t>(sorted_[s])];
  anyPeriodic_ = domain.periodic[0] || domain.periodic[1] || domain.periodic[2];
}

void NeighbourGrid::findNeighbours(const std::vector<Vec3>& /*x (sorted copy kept by build)*/, int nQuery, int nFluid,
                                   const Kernel_CubicSpline& kernel, NeighbourLists& out) const {
  const double support = kernel.support();
  const float support2f = static_cast<float>(support * support) * 1.0001f;
  const double eta2 = 0.01 * kernel.h() * kernel.h();
  if (out.stride == 0) out.stride = 96;
  out.count.assign(static_cast<std::size_t>(nQuery), 0);
  out.countFluid.assign(static_cast<std::size_t>(nQuery), 0);
  const long ncell = static_cast<long>(dims_[0]) * dims_[1] * dims_[2];
  float periodF[3], halfF[3];
  for (int k = 0; k < 3; ++k) {
    periodF[k] = domain_.periodic[k] ? static_cast<float>(domain_.hi[k] - domain_.lo[k]) : 0.0f;
    halfF[k] = domain_.periodic[k] ? 0.5f * periodF[k] : 1e30f;
  }
  auto wrapf = [&](float e, int k) {
    if (e > halfF[k]) return e - periodF[k];
    if (e < -halfF[k]) return e + periodF[k];
    return e;
  };
  for (;;) {
    out.pairs.resize(static_cast<std::size_t>(nQuery) * static_cast<std::size_t>(out.stride));
    int overflow = 0;
#pragma omp parallel reduction(max : overflow)
    {
      std::vector<Pair> wallBuf;
      wallBuf.reserve(64);
      Pair scratch{};  // target of the pairs beyond the stride (counted, then the search redone)
      // candidates of the current cell: positions (float, relative to the cell) and indices
      std::vector<float> cx, cy, cz;
      std::vector<int> cidx;
      std::vector<Vec3> cpos;
      std::vector<float> r2c;  // squared distance to each candidate
      std::vector<int> hits;   // candidates within the support
#pragma omp for schedule(dynamic, 64)
      for (long cell = 0; cell < ncell; ++cell) {
        const int s0 = cellStart_[static_cast<std::size_t>(cell)], s1 = cellStart_[static_cast<std::size_t>(cell) + 1];
        bool anyQuery = false;
        for (int s = s0; s < s1 && !anyQuery; ++s) anyQuery = sorted_[static_cast<std::size_t>(s)] < nQuery;
        if (!anyQuery) continue;
        int c[3] = {static_cast<int>(cell % dims_[0]), static_cast<int>((cell / dims_[0]) % dims_[1]),
                    static_cast<int>(cell / (static_cast<long>(dims_[0]) * dims_[1]))};
        const Vec3 ref = sortedX_[static_cast<std::size_t>(s0)];
        cx.clear();
        cy.clear();
        cz.clear();
        cidx.clear();
        cpos.clear();
        int lo[3], hi[3];
        for (int k = 0; k < 3; ++k) {
          if (domain_.periodic[k]) {
            lo[k] = c[k] - 1;
            hi[k] = c[k] + 1;
          } else {
            lo[k] = std::max(0, c[k] - 1);
            hi[k] = std::min(dims_[k] - 1, c[k] + 1);
          }
        }
        for (int kz = lo[2]; kz <= hi[2]; ++kz) {
          const int zz = (kz + dims_[2]) % dims_[2];
          for (int ky = lo[1]; ky <= hi[1]; ++ky) {
            const int yy = (ky + dims_[1]) % dims_[1];
            for (int kx = lo[0]; kx <= hi[0]; ++kx) {
              const int xx = (kx + dims_[0]) % dims_[0];
              const std::size_t nc = (static_cast<std::size_t>(zz) * static_cast<std::size_t>(dims_[1]) + static_cast<std::size_t>(yy)) * static_cast<std::size_t>(dims_[0]) + static_cast<std::size_t>(xx);
              for (int s = cellStart_[nc]; s < cellStart_[nc + 1]; ++s) {
                Vec3 d = sortedX_[static_cast<std::size_t>(s)] - ref;
                if (anyPeriodic_) d = domain_.minimumImage(d);  // once per candidate and cell
                cx.push_back(static_cast<float>(d[0]));
                cy.push_back(static_cast<float>(d[1]));
                cz.push_back(static_cast<float>(d[2]));
                cidx.push_back(sorted_[static_cast<std::size_t>(s)]);
                cpos.push_back(d);
              }
            }
          }
        }
        const int nc = static_cast<int>(cidx.size());
        r2c.resize(cidx.size());
        hits.resize(cidx.size());
        for (int s = s0; s < s1; ++s) {
          const int a = sorted_[static_cast<std::size_t>(s)];
          if (a >= nQuery) continue;
          Vec3 da = sortedX_[static_cast<std::size_t>(s)] - ref;
          if (anyPeriodic_) da = domain_.minimumImage(da);
          const float ax = static_cast<float>(da[0]), ay = static_cast<float>(da[1]), az = static_cast<float>(da[2]);
          Pair* dst = out.pairs.data() + static_cast<std::size_t>(a) * static_cast<std::size_t>(out.stride);
          int nf = 0;
          wallBuf.clear();
          // distances to all candidates first (a branch-free loop the compiler vectorises),
          // then the few within the support
          if (anyPeriodic_) {
            for (int q = 0; q < nc; ++q) {
              const float ex = wrapf(cx[static_cast<std::size_t>(q)] - ax, 0);
              const float ey = wrapf(cy[static_cast<std::size_t>(q)] - ay, 1);
              const float ez = wrapf(cz[static_cast<std::size_t>(q)] - az, 2);
              r2c[static_cast<std::size_t>(q)] = ex * ex + ey * ey + ez * ez;
            }
          } else {
            const float* px = cx.data();
            const float* py = cy.data();
            const float* pz = cz.data();
            float* pr = r2c.data();
#pragma omp simd
            for (int q = 0; q < nc; ++q) {
              const float ex = px[q] - ax, ey = py[q] - ay, ez = pz[q] - az;
              pr[q] = ex * ex + ey * ey + ez * ez;
            }
          }
          // the candidates within the support, compacted without a branch (about one in six
          // is a neighbour, a branch on it mispredicted at every neighbour)
          int nh = 0;
          {
            const float* pr = r2c.data();
            int* ph = hits.data();
            for (int q = 0; q < nc; ++q) {
              ph[nh] = q;
              nh += pr[q] < support2f ? 1 : 0;
            }
          }
          for (int h = 0; h < nh; ++h) {
            const int q = hits[static_cast<std::size_t>(h)];
            const int b = cidx[static_cast<std::size_t>(q)];
            if (b == a) continue;
            Vec3 d = cpos[static_cast<std::size_t>(q)] - da;
            if (anyPeriodic_) {
              for (int k = 0; k < 3; ++k) {
                if (!domain_.periodic[k]) continue;
                const double L = domain_.hi[k] - domain_.lo[k];
                if (d[k] > 0.5 * L) d[k] -= L;
                else if (d[k] < -0.5 * L) d[k] += L;
              }
            }
            const double r2 = d.squaredNorm();
            if (r2 >= support * support) continue;
            const double r = std::sqrt(r2);
            const double dw = kernel.dWdr(r);
            // fields written in place: a Pair assembled on the stack and copied stalled on
            // store forwarding (a fifth of the search's time, perf annotate)
            Pair* pr = &scratch;
            if (b < nFluid) {
              if (nf < out.stride) pr = dst + nf;
              ++nf;
            } else {
              wallBuf.emplace_back();
              pr = &wallBuf.back();
            }
            pr->j = b;
            pr->W = static_cast<float>(kernel.W(r));
            // grad_a W_ab = (x_a - x_b)/r dW/dr = -d/r dW/dr
            const double g = r > 0 ? -dw / r : 0.0;
            pr->G = static_cast<float>(g);
            pr->rx = static_cast<float>(d[0]);
            pr->ry = static_cast<float>(d[1]);
            pr->rz = static_cast<float>(d[2]);
            // r_ab . grad_a W_ab = r dW/dr
            pr->F = static_cast<float>(r * dw / (r2 + eta2));
          }
          // the order is deterministic: cells and their contents are scanned in a fixed order
          const int total = nf + static_cast<int>(wallBuf.size());
          if (total > out.stride) {
            overflow = std::max(overflow, total);
          } else {
            for (std::size_t k = 0; k < wallBuf.size(); ++k) dst[nf + static_cast<int>(k)] = wallBuf[k];
          }
          out.count[static_cast<std::size_t>(a)] = total;
          out.countFluid[static_cast<std::size_t>(a)] = nf;
        }
      }
    }
    if (overflow == 0) break;
    out.stride = overflow + 16;
  }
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

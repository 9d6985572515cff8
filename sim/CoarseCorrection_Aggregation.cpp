#include "sim/CoarseCorrection_Aggregation.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sccmix::sim {

namespace {
/// Start of the unknowns' bounding box, m (beyond any coordinate).
constexpr double kUnbounded_m = 1e300;
/// A grid of more than kMaxCellsPerUnknown n + kMaxCellsExtra cells is a sparse cloud: no
/// coarse level (its setup would cost more than it saves).
constexpr long kMaxCellsPerUnknown = 50;
constexpr long kMaxCellsExtra = 1000;
/// The band of A_c: the 27 cells around a cell, offset (dx, dy, dz) at
/// (dz + 1) 9 + (dy + 1) 3 + (dx + 1); the cell itself at kBandCentre.
constexpr int kBand = 27;
constexpr std::size_t kBandCentre = 13;
/// Smallest pivot of the LDL^T factorisation relative to the largest: below it the coarse
/// matrix counts as singular.
constexpr double kMinRelativePivot = 1e-12;
/// Aggregates per dynamically scheduled chunk of the coarse matrix's assembly.
constexpr int kAggregateChunk = 16;
}  // namespace

bool CoarseCorrection_Aggregation::setup(const std::vector<Vec3>& x, int n,
                                         const std::vector<std::uint8_t>& dirichlet,
                                         const std::vector<double>& diag, const NeighbourLists& nl,
                                         double wScale, double cell_m,
                                         const std::vector<double>& rhoRel,
                                         const std::vector<double>& rowScale, int components) {
  active_ = false;
  components_ = std::max(1, components);
  const std::size_t N = static_cast<std::size_t>(n);
  agg_.assign(N, -1);
  ec_.resize(0, components_);
  const double c = cell_m;
  Vec3 lo = Vec3::Constant(kUnbounded_m), hi = Vec3::Constant(-kUnbounded_m);
  for (std::size_t a = 0; a < N; ++a) {
    if (dirichlet[a]) continue;
    lo = lo.cwiseMin(x[a]);
    hi = hi.cwiseMax(x[a]);
  }
  if (!(lo.x() <= hi.x())) return false;  // no unknowns
  std::array<long, 3> dims{};
  for (int k = 0; k < 3; ++k)
    dims[static_cast<std::size_t>(k)] = static_cast<long>((hi[k] - lo[k]) / c) + 1;
  const long cells = dims[0] * dims[1] * dims[2];
  if (cells > kMaxCellsPerUnknown * n + kMaxCellsExtra) return false;  // a sparse cloud
  std::vector<int> cellId(static_cast<std::size_t>(cells), -1);
  std::vector<std::array<int, 3>> coords;  // of each aggregate
  for (std::size_t a = 0; a < N; ++a) {
    if (dirichlet[a]) continue;
    std::array<int, 3> q{};
    for (int k = 0; k < 3; ++k)
      q[static_cast<std::size_t>(k)] =
          std::clamp(static_cast<int>((x[a][k] - lo[k]) / c), 0,
                     static_cast<int>(dims[static_cast<std::size_t>(k)] - 1));
    const std::size_t key =
        static_cast<std::size_t>((static_cast<long>(q[2]) * dims[1] + q[1]) * dims[0] + q[0]);
    if (cellId[key] < 0) {
      cellId[key] = static_cast<int>(coords.size());
      coords.push_back(q);
    }
    agg_[a] = cellId[key];
  }
  const std::size_t nc = coords.size();
  // A_c(I, J) in a dense band of the 27 cells around I: couplings reach the adjacent cells only.
  // Each aggregate's rows are summed by one thread in row order (the same sums as a serial
  // pass over the rows): the aggregates' rows in a counting sort by aggregate.
  std::vector<int> rowStart(nc + 1, 0), rows(N);
  for (std::size_t a = 0; a < N; ++a)
    if (agg_[a] >= 0) ++rowStart[static_cast<std::size_t>(agg_[a]) + 1];
  for (std::size_t I = 0; I < nc; ++I) rowStart[I + 1] += rowStart[I];
  {
    std::vector<int> fill(rowStart.begin(), rowStart.end() - 1);
    for (std::size_t a = 0; a < N; ++a)
      if (agg_[a] >= 0)
        rows[static_cast<std::size_t>(fill[static_cast<std::size_t>(agg_[a])]++)] =
            static_cast<int>(a);
  }
  std::vector<double> band(nc * kBand, 0.0);
  int beyond = 0;  // a coupling beyond the adjacent cells
#pragma omp parallel for schedule(dynamic, kAggregateChunk) reduction(| : beyond)
  for (long I = 0; I < static_cast<long>(nc); ++I) {
    const auto& qi = coords[static_cast<std::size_t>(I)];
    double* bandI = band.data() + static_cast<std::size_t>(I) * kBand;
    for (int q = rowStart[static_cast<std::size_t>(I)];
         q < rowStart[static_cast<std::size_t>(I) + 1]; ++q) {
      const std::size_t a = static_cast<std::size_t>(rows[static_cast<std::size_t>(q)]);
      bandI[kBandCentre] += diag[a];
      const std::size_t e0 = nl.start[a];
      const std::size_t e1 = e0 + static_cast<std::size_t>(nl.countFluid[a]);
      for (std::size_t e = e0; e < e1; ++e) {
        const std::size_t b = static_cast<std::size_t>(nl.j[e]);
        const int J = agg_[b];
        if (J < 0 || nl.F[e] == 0.0f) continue;
        const auto& qj = coords[static_cast<std::size_t>(J)];
        const int dx = qj[0] - qi[0], dy = qj[1] - qi[1], dz = qj[2] - qi[2];
        if (std::abs(dx) > 1 || std::abs(dy) > 1 || std::abs(dz) > 1) {
          beyond = 1;
          continue;
        }
        bandI[static_cast<std::size_t>((dz + 1) * 9 + (dy + 1) * 3 + (dx + 1))] -=
            wScale * static_cast<double>(nl.F[e]) *
            (rhoRel.empty() ? 1.0 : 2.0 / (rhoRel[a] + rhoRel[b])) *
            (rowScale.empty() ? 1.0 : rowScale[a] * rowScale[b]);
      }
    }
  }
  if (beyond) return false;
  // the band to a sparse matrix: the neighbour cell of each offset through the cell index
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(nc * kBand);
  for (std::size_t I = 0; I < nc; ++I) {
    const auto& q = coords[I];
    for (int o = 0; o < kBand; ++o) {
      const double v = band[I * kBand + static_cast<std::size_t>(o)];
      if (v == 0.0) continue;
      const int jx = q[0] + o % 3 - 1, jy = q[1] + (o / 3) % 3 - 1, jz = q[2] + o / 9 - 1;
      const std::size_t key =
          static_cast<std::size_t>((static_cast<long>(jz) * dims[1] + jy) * dims[0] + jx);
      t.emplace_back(static_cast<int>(I), cellId[key], v);
    }
  }
  Eigen::SparseMatrix<double> Ac(static_cast<long>(nc), static_cast<long>(nc));
  Ac.setFromTriplets(t.begin(), t.end());
  ldlt_.compute(Ac);
  if (ldlt_.info() != Eigen::Success) return false;
  // a coarse matrix that is numerically singular (an aggregate set without a Dirichlet coupling)
  const Eigen::VectorXd Dc = ldlt_.vectorD();
  if (!(Dc.minCoeff() > kMinRelativePivot * Dc.maxCoeff())) return false;
  rc_.resize(static_cast<long>(nc), components_);
  ec_.setZero(static_cast<long>(nc), components_);
  active_ = true;
  return true;
}

void CoarseCorrection_Aggregation::solveCoarse(const std::vector<double>& r) {
  rc_.setZero();
  const std::size_t D = static_cast<std::size_t>(components_);
  for (std::size_t a = 0; a < agg_.size(); ++a)
    if (agg_[a] >= 0)
      for (std::size_t c = 0; c < D; ++c) rc_(agg_[a], static_cast<long>(c)) += r[D * a + c];
  ec_ = ldlt_.solve(rc_);
}

}  // namespace sccmix::sim

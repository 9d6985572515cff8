// Matrix-free preconditioned conjugate gradients with a deterministic reduction.
//
// References:
//   Hestenes M.R., Stiefel E. (1952) Methods of conjugate gradients for solving linear
//   systems. J. Res. Nat. Bur. Standards 49(6), 409-436.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/CoarseCorrection_Aggregation.h"

namespace sccmix::sim {

/// Dot product summed in fixed blocks, so that the result does not depend on the number
/// of threads or on scheduling (same input -> same output).
inline double deterministicDot(const std::vector<double>& a, const std::vector<double>& b,
                               std::vector<double>& blockSums) {
  constexpr long kBlock = 2048;
  const long n = static_cast<long>(a.size());
  const long nb = (n + kBlock - 1) / kBlock;
  blockSums.assign(static_cast<std::size_t>(nb), 0.0);
#pragma omp parallel for schedule(static)
  for (long blk = 0; blk < nb; ++blk) {
    double s = 0;
    const long e = std::min(n, (blk + 1) * kBlock);
    for (long i = blk * kBlock; i < e; ++i)
      s += a[static_cast<std::size_t>(i)] * b[static_cast<std::size_t>(i)];
    blockSums[static_cast<std::size_t>(blk)] = s;
  }
  double s = 0;
  for (double v : blockSums) s += v;
  return s;
}

/// Preconditioned CG for a symmetric positive definite operator on `rows` rows of `dim`
/// unknowns each. applyRows(x, y, r0, r1): y = A x for rows [r0, r1); precondRows(r, z,
/// r0, r1): z = M^-1 r for those rows. Rows are processed in fixed blocks, fused with the
/// dot products (3 parallel regions per iteration), and the dot products are summed block
/// by block in a fixed order, so the result does not depend on the number of threads.
/// Reports like Eigen's solvers: info() (Eigen::Success or Eigen::NoConvergence),
/// iterations(), error() (relative residual |b - A x| / |b|, or / setReferenceNorm()).
/// Non-convergence is a result, not an exception. An optional coarse correction
/// (CoarseCorrection_Aggregation) adds its global term to the preconditioner: z = M^-1 r + P A_c^-1
/// P^T r (one more region per iteration).
class ConjugateGradient {
 public:
  void setTolerance(double tol) { tol_ = tol; }
  void setMaxIterations(int n) { maxIter_ = n; }
  /// > 0: error() = |b - A x| / referenceNorm instead of / |b| (e.g. the residual of a
  /// naive start, so that the tolerance is relative to the part of the solution that the
  /// iterations have to find). 0: |b|.
  void setReferenceNorm(double norm) { refNorm_ = norm; }

  template <class ApplyRows, class PrecondRows>
  void solve(const ApplyRows& applyRows, const PrecondRows& precondRows, int rows, int dim,
             const std::vector<double>& b, std::vector<double>& x) {
    NoCoarseCorrection none;
    solve(applyRows, precondRows, rows, dim, b, x, none);
  }

  /// Rows per block (of the operator's application and of the dot products' partial sums).
  static constexpr int kBlock = 512;
  /// Blocks per dynamically scheduled chunk of the operator's application (the rows'
  /// lengths differ).
  static constexpr int kBlocksPerChunk = 4;

  /// applyRows(r0, r1) over rows [0, rows) in the blocks and chunks the solve applies the
  /// operator in (a whole y = A x outside a solve, e.g. to measure it).
  template <class ApplyRows>
  static void applyInBlocks(const ApplyRows& applyRows, int rows) {
    const int nb = (rows + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(dynamic, kBlocksPerChunk)
    for (int blk = 0; blk < nb; ++blk) applyRows(blk * kBlock, std::min(rows, (blk + 1) * kBlock));
  }

  template <class ApplyRows, class PrecondRows, class Coarse>
  void solve(const ApplyRows& applyRows, const PrecondRows& precondRows, int rows, int dim,
             const std::vector<double>& b, std::vector<double>& x, Coarse& coarse) {
    const std::size_t n = b.size();
    const int nb = (rows + kBlock - 1) / kBlock;
    r_.resize(n);
    z_.resize(n);
    p_.resize(n);
    q_.resize(n);
    s1_.assign(static_cast<std::size_t>(nb), 0.0);
    s2_.assign(static_cast<std::size_t>(nb), 0.0);
    s3_.assign(static_cast<std::size_t>(nb), 0.0);
    auto lo = [&](int blk) { return blk * kBlock; };
    auto hi = [&](int blk) { return std::min(rows, (blk + 1) * kBlock); };
    const std::size_t D = static_cast<std::size_t>(dim);
    start(applyRows, precondRows, rows, D, b, x, coarse);
    const double bnorm0 = std::sqrt(sum(s1_));
    const double bnorm = refNorm_ > 0 ? refNorm_ : bnorm0;
    iterations_ = 0;
    if (bnorm0 == 0.0) {
      std::fill(x.begin(), x.end(), 0.0);
      error_ = 0;
      info_ = Eigen::Success;
      return;
    }
    error_ = std::sqrt(sum(s2_)) / bnorm;
    double rz = sum(s3_);
    while (error_ > tol_ && iterations_ < maxIter_) {
      // q = A p, p.q
#pragma omp parallel for schedule(dynamic, kBlocksPerChunk)
      for (int blk = 0; blk < nb; ++blk) {
        applyRows(p_, q_, lo(blk), hi(blk));
        double pq = 0;
        for (std::size_t i = static_cast<std::size_t>(lo(blk)) * D;
             i < static_cast<std::size_t>(hi(blk)) * D; ++i)
          pq += p_[i] * q_[i];
        s1_[static_cast<std::size_t>(blk)] = pq;
      }
      const double pq = sum(s1_);
      if (!(pq > 0)) break;
      const double alpha = rz / pq;
      // x += alpha p, r -= alpha q, z = M^-1 r, |r|^2, r.z
#pragma omp parallel for schedule(static)
      for (int blk = 0; blk < nb; ++blk) {
        double rr = 0;
        for (std::size_t i = static_cast<std::size_t>(lo(blk)) * D;
             i < static_cast<std::size_t>(hi(blk)) * D; ++i) {
          x[i] += alpha * p_[i];
          r_[i] -= alpha * q_[i];
          rr += r_[i] * r_[i];
        }
        s2_[static_cast<std::size_t>(blk)] = rr;
        if constexpr (!Coarse::kEnabled)
          s3_[static_cast<std::size_t>(blk)] =
              precondDot(precondRows, coarse, lo(blk), hi(blk), D, false);
      }
      if constexpr (Coarse::kEnabled) coarsePrecondition(precondRows, coarse, rows, D, false);
      ++iterations_;
      error_ = std::sqrt(sum(s2_)) / bnorm;
      const double rzNew = sum(s3_);
      const double beta = rzNew / rz;
      rz = rzNew;
      if (error_ <= tol_) break;
#pragma omp parallel for schedule(static)
      for (int blk = 0; blk < nb; ++blk)
        for (std::size_t i = static_cast<std::size_t>(lo(blk)) * D;
             i < static_cast<std::size_t>(hi(blk)) * D; ++i)
          p_[i] = z_[i] + beta * p_[i];
    }
    info_ = error_ <= tol_ ? Eigen::Success : Eigen::NoConvergence;
  }

  Eigen::ComputationInfo info() const {
    return info_;
  }
  int iterations() const {
    return iterations_;
  }
  double error() const {
    return error_;
  }

 private:
  static double sum(const std::vector<double>& v) {
    double t = 0;
    for (double e : v) t += e;
    return t;
  }

  /// r = b - A x, z = M^-1 r, p = z, and per block |b|^2 (s1_), |r|^2 (s2_), r.z (s3_).
  /// Blocks of A x are handed out dynamically (the rows' lengths differ); each block's sums
  /// land in its own slot, so the order is fixed.
  template <class ApplyRows, class PrecondRows, class Coarse>
  void start(const ApplyRows& applyRows, const PrecondRows& precondRows, int rows, std::size_t D,
             const std::vector<double>& b, const std::vector<double>& x, Coarse& coarse) {
    const int nb = (rows + kBlock - 1) / kBlock;
    auto lo = [&](int blk) { return blk * kBlock; };
    auto hi = [&](int blk) { return std::min(rows, (blk + 1) * kBlock); };
#pragma omp parallel for schedule(dynamic, kBlocksPerChunk)
    for (int blk = 0; blk < nb; ++blk) {
      applyRows(x, q_, lo(blk), hi(blk));
      double bb = 0, rr = 0;
      for (std::size_t i = static_cast<std::size_t>(lo(blk)) * D;
           i < static_cast<std::size_t>(hi(blk)) * D; ++i) {
        r_[i] = b[i] - q_[i];
        bb += b[i] * b[i];
        rr += r_[i] * r_[i];
      }
      s1_[static_cast<std::size_t>(blk)] = bb;
      s2_[static_cast<std::size_t>(blk)] = rr;
      if constexpr (!Coarse::kEnabled)
        s3_[static_cast<std::size_t>(blk)] =
            precondDot(precondRows, coarse, lo(blk), hi(blk), D, true);
    }
    if constexpr (Coarse::kEnabled) coarsePrecondition(precondRows, coarse, rows, D, true);
  }

  /// With a coarse correction (only): e_c = A_c^-1 P^T r first, then z = M^-1 r + P e_c and
  /// r.z per block (s3_) in a pass of its own (init: also p = z). Without one, the block
  /// loops fuse the preconditioner.
  template <class PrecondRows, class Coarse>
  void coarsePrecondition(const PrecondRows& precondRows, Coarse& coarse, int rows, std::size_t D,
                          bool init) {
    const int nb = (rows + kBlock - 1) / kBlock;
    coarse.solveCoarse(r_);
#pragma omp parallel for schedule(static)
    for (int blk = 0; blk < nb; ++blk)
      s3_[static_cast<std::size_t>(blk)] = precondDot(precondRows, coarse, blk * kBlock,
                                                      std::min(rows, (blk + 1) * kBlock), D, init);
  }

  /// z = M^-1 r (+ the coarse term) on rows [r0, r1); returns their r . z; init: also p = z.
  template <class PrecondRows, class Coarse>
  double precondDot(const PrecondRows& precondRows, const Coarse& coarse, int r0, int r1,
                    std::size_t D, bool init) {
    precondRows(r_, z_, r0, r1);
    if constexpr (Coarse::kEnabled) coarse.addCoarse(z_, r0, r1);
    double rz = 0;
    for (std::size_t i = static_cast<std::size_t>(r0) * D; i < static_cast<std::size_t>(r1) * D;
         ++i) {
      rz += r_[i] * z_[i];
      if (init) p_[i] = z_[i];
    }
    return rz;
  }

  double tol_ = 1e-4;
  double refNorm_ = 0;
  int maxIter_ = 500;
  int iterations_ = 0;
  double error_ = 0;
  Eigen::ComputationInfo info_ = Eigen::Success;
  std::vector<double> r_, z_, p_, q_, s1_, s2_, s3_;
};

}  // namespace sccmix::sim

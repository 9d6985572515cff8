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
    for (long i = blk * kBlock; i < e; ++i) s += a[static_cast<std::size_t>(i)] * b[static_cast<std::size_t>(i)];
    blockSums[static_cast<std::size_t>(blk)] = s;
  }
  double s = 0;
  for (double v : blockSums) s += v;
  return s;
}

/// Preconditioned CG for a symmetric positive definite operator given as
/// apply(x, y): y = A x and precond(r, z): z = M^-1 r. Reports like Eigen's solvers:
/// info() (Eigen::Success or Eigen::NoConvergence), iterations(), error() (relative
/// residual |b - A x| / |b|). Non-convergence is a result, not an exception.
class ConjugateGradient {
 public:
  void setTolerance(double tol) { tol_ = tol; }
  void setMaxIterations(int n) { maxIter_ = n; }

  template <class Apply, class Precond>
  void solve(const Apply& apply, const Precond& precond, const std::vector<double>& b,
             std::vector<double>& x) {
    const std::size_t n = b.size();
    r_.resize(n);
    z_.resize(n);
    p_.resize(n);
    q_.resize(n);
    apply(x, q_);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < static_cast<long>(n); ++i) r_[static_cast<std::size_t>(i)] = b[static_cast<std::size_t>(i)] - q_[static_cast<std::size_t>(i)];
    const double bnorm = std::sqrt(deterministicDot(b, b, blocks_));
    iterations_ = 0;
    if (bnorm == 0.0) {
      std::fill(x.begin(), x.end(), 0.0);
      error_ = 0;
      info_ = Eigen::Success;
      return;
    }
    double rnorm = std::sqrt(deterministicDot(r_, r_, blocks_));
    error_ = rnorm / bnorm;
    if (error_ <= tol_) {
      info_ = Eigen::Success;
      return;
    }
    precond(r_, z_);
    p_ = z_;
    double rz = deterministicDot(r_, z_, blocks_);
    while (iterations_ < maxIter_) {
      apply(p_, q_);
      const double pq = deterministicDot(p_, q_, blocks_);
      if (!(pq > 0)) break;
      const double alpha = rz / pq;
#pragma omp parallel for schedule(static)
      for (long i = 0; i < static_cast<long>(n); ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        x[k] += alpha * p_[k];
        r_[k] -= alpha * q_[k];
      }
      ++iterations_;
      rnorm = std::sqrt(deterministicDot(r_, r_, blocks_));
      error_ = rnorm / bnorm;
      if (error_ <= tol_) break;
      precond(r_, z_);
      const double rzNew = deterministicDot(r_, z_, blocks_);
      const double beta = rzNew / rz;
      rz = rzNew;
#pragma omp parallel for schedule(static)
      for (long i = 0; i < static_cast<long>(n); ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        p_[k] = z_[k] + beta * p_[k];
      }
    }
    info_ = error_ <= tol_ ? Eigen::Success : Eigen::NoConvergence;
  }

  Eigen::ComputationInfo info() const { return info_; }
  int iterations() const { return iterations_; }
  double error() const { return error_; }

 private:
  double tol_ = 1e-4;
  int maxIter_ = 500;
  int iterations_ = 0;
  double error_ = 0;
  Eigen::ComputationInfo info_ = Eigen::Success;
  std::vector<double> r_, z_, p_, q_, blocks_;
};

}  // namespace sccmix::sim

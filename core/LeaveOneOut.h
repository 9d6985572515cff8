#pragma once
// The data of a fit without one row: what a leave-one-out refit (the surrogates' check of
// their closed-form leave-one-out errors) fits to.
#include <Eigen/Dense>
#include <utility>

namespace sccmix::core {

/// X and y without row i.
inline std::pair<Eigen::MatrixXd, Eigen::VectorXd> withoutRow(const Eigen::MatrixXd& X,
                                                              const Eigen::VectorXd& y,
                                                              Eigen::Index i) {
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd Xo(n - 1, X.cols());
  Eigen::VectorXd yo(n - 1);
  for (Eigen::Index j = 0, r = 0; j < n; ++j)
    if (j != i) {
      Xo.row(r) = X.row(j);
      yo[r++] = y[j];
    }
  return {Xo, yo};
}

}  // namespace sccmix::core

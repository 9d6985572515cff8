#include "Surrogate_Quadratic.h"

#include <Eigen/Dense>
#include <cmath>

#include "Errors.h"
#include "LeaveOneOut.h"

namespace sccmix::core {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

/// The surface's terms at z: 1, z_d, then z_d^2, then z_d z_e (d < e), the first `p`.
VectorXd terms(const std::vector<double>& z, Eigen::Index p) {
  std::vector<double> t = {1.0};
  for (double v : z) t.push_back(v);
  for (double v : z) t.push_back(v * v);
  for (std::size_t d = 0; d < z.size(); ++d)
    for (std::size_t e = d + 1; e < z.size(); ++e) t.push_back(z[d] * z[e]);
  VectorXd out(p);
  for (Eigen::Index i = 0; i < p; ++i) out[i] = t[static_cast<std::size_t>(i)];
  return out;
}

/// The most terms (full, without cross terms, linear) that leave one residual degree of
/// freedom with n rows; 0 if not even the linear surface does.
Eigen::Index termCount(std::size_t dims, std::size_t n) {
  const std::size_t full = 1 + 2 * dims + dims * (dims - 1) / 2;
  for (std::size_t p : {full, 1 + 2 * dims, 1 + dims})
    if (p < n) return static_cast<Eigen::Index>(p);
  return 0;
}

}  // namespace

struct Surrogate_Quadratic::Output {
  MatrixXd H;  ///< terms of the rows
  VectorXd y, b;
  Eigen::LDLT<MatrixXd> hth;  ///< of H^T H
  double s2 = 0;              ///< residual variance
  bool sdKnown = false;

  static Output at(const MatrixXd& H, const VectorXd& y) {
    Output o;
    o.H = H;
    o.y = y;
    o.hth.compute(H.transpose() * H);
    if (o.hth.info() != Eigen::Success || !(o.hth.rcond() > 1e-13))
      throw InputError("quadratic fit", "design matrix",
                       "singular: the rows do not determine "
                       "the surface's terms");
    o.b = o.hth.solve(H.transpose() * y);
    const Eigen::Index dof = H.rows() - H.cols();
    o.sdKnown = dof > 0;
    if (o.sdKnown) o.s2 = (y - H * o.b).squaredNorm() / static_cast<double>(dof);
    return o;
  }
};

Surrogate_Quadratic::Surrogate_Quadratic(const FlowTimeSamples& samples) : samples_(samples) {
  source_ = samples.source;
  description_ = samples.description;
  ranges_ = regressionInputRanges(samples);
  for (int k = 0; k < kFlowOutputs; ++k) {
    const auto& rows = rows_[static_cast<std::size_t>(k)] = samples.rowsOf(k);
    const OutputScaling& sc = scaling_[static_cast<std::size_t>(k)] =
        OutputScaling::of(samples, rows);
    if (sc.dims.empty()) continue;
    const Eigen::Index p = termCount(sc.dims.size(), rows.size());
    if (p == 0) continue;
    output_ranges_[static_cast<std::size_t>(k)] = sc.ranges;
    const auto n = static_cast<Eigen::Index>(rows.size());
    MatrixXd H(n, p);
    VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      H.row(i) = terms(scaled(k, samples_.x[rows[static_cast<std::size_t>(i)]]), p).transpose();
      y[i] = std::log(*samples_.y[rows[static_cast<std::size_t>(i)]][k]);
    }
    auto out = std::make_shared<const Output>(Output::at(H, y));
    OutputFit& f = fits_[static_cast<std::size_t>(k)];
    f.fitted = true;
    f.rows = static_cast<int>(n);
    for (Eigen::Index j = 0; j < p; ++j)
      f.parameters.push_back({"b" + std::to_string(j), out->b[j]});
    f.parameters.push_back({"residual_sd_ln_t", std::sqrt(out->s2)});
    // PRESS: the leave-one-out residual is e_i / (1 - h_ii).
    const MatrixXd HtHiHt = out->hth.solve(H.transpose());
    const VectorXd e = y - H * out->b;
    std::vector<double> pred, obs;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double hii = H.row(i).dot(HtHiHt.col(i));
      pred.push_back(std::exp(y[i] - e[i] / (1 - hii)));
      obs.push_back(std::exp(y[i]));
    }
    f.loo = summariseErrors(pred, obs, true);
    out_[static_cast<std::size_t>(k)] = std::move(out);
  }
}

std::vector<double> Surrogate_Quadratic::scaled(int k, const FlowInputs& x) const {
  const OutputScaling& sc = scaling_[static_cast<std::size_t>(k)];
  const FlowInputs z = sc.scaled(x);
  return {z.begin(), z.begin() + static_cast<std::ptrdiff_t>(sc.dims.size())};
}

std::optional<std::pair<double, std::optional<double>>> Surrogate_Quadratic::predictLog(
    int k, const FlowInputs& q) const {
  const auto& o = out_[static_cast<std::size_t>(k)];
  if (!o) return std::nullopt;
  const VectorXd h = terms(scaled(k, q), o->b.size());
  const double m = h.dot(o->b);
  std::optional<double> sd;
  if (o->sdKnown) sd = std::sqrt(o->s2 * (1 + h.dot(o->hth.solve(h))));
  return std::make_pair(m, sd);
}

std::vector<double> Surrogate_Quadratic::leaveOneOutByRefit(int k) const {
  const auto& o = out_[static_cast<std::size_t>(k)];
  std::vector<double> out;
  if (!o) return out;
  const Eigen::Index n = o->H.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto [H, y] = withoutRow(o->H, o->y, i);
    const VectorXd b = (H.transpose() * H).ldlt().solve(H.transpose() * y);
    out.push_back(std::exp(o->H.row(i).dot(b)));
  }
  return out;
}

FlowTimePrediction Surrogate_Quadratic::predict(double eta, double rho, double tau) const {
  const FlowInputs q = checkedQuery(eta, rho, tau);
  FlowTimePrediction p = blankPrediction(q);
  p.uncertainty_known = true;
  for (int k = 0; k < kFlowOutputs; ++k) {
    const auto ml = predictLog(k, q);
    if (!ml) continue;
    const double m = ml->first;
    std::optional<double> sd;
    if (ml->second) {
      const double v = *ml->second * *ml->second;
      sd = std::exp(m + 0.5 * v) * std::sqrt(std::expm1(v));
    } else {
      p.uncertainty_known = false;
    }
    setPrediction(p, k, std::exp(m), sd);
  }
  return p;
}

}  // namespace sccmix::core

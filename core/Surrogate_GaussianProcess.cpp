#include "Surrogate_GaussianProcess.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlopt.hpp>

#include "Errors.h"
#include "GaussianProcessKernels.h"
#include "LeaveOneOut.h"

namespace sccmix::core {

using Eigen::ArrayXXd;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kSqrt5 = 2.23606797749978969641;
constexpr double kLn2Pi = 1.83787706640934548356;
// Bounds of the hyperparameters (scaled inputs span 1): each length scale from the widest gap
// between the input's sampled values (the rows cannot show features finer than that; below
// it the likelihood has optima that do not interpolate between the rows of a grid) to 30
// ranges (the input acts linearly, through the mean); the noise ratio up to the signal's own
// variance.
constexpr double kMaxLength = 30.0, kMaxNoiseRatio = 1.0;
// The fixed first start: length scales half the range, noise 1e-4 of the signal.
constexpr double kStartLength = 0.5, kStartNoiseRatio = 1e-4;
// The random starts: length scales in [0.1, 3], noise ratios in [1e-6, 0.1], log-uniform.
constexpr double kRandLengthLo = 0.1, kRandLengthHi = 3.0, kRandNoiseLo = 1e-6, kRandNoiseHi = 0.1;
// Each local search: at most 150 likelihoods; stopped when ln l and ln g move by less than
// 1e-4 (relative) or the log likelihood by less than 1e-6 (no prediction changes in print).
constexpr int kMaxEvaluationsPerStart = 150;
constexpr double kXtolRel = 1e-4, kFtolAbs = 1e-6;

/// Deterministic uniform numbers in [0, 1) (splitmix64), the same on every platform.
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : s_(seed) {}
  double operator()() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t s_;
};

MatrixXd designMatrix(const MatrixXd& Z, bool linear) {
  MatrixXd H(Z.rows(), linear ? Z.cols() + 1 : 1);
  H.col(0).setOnes();
  if (linear) H.rightCols(Z.cols()) = Z;
  return H;
}

/// Matern 5/2 of the scaled distance r and the factor of its derivative in ln l_d.
ArrayXXd matern(const ArrayXXd& r) {
  return (1 + kSqrt5 * r + (5.0 / 3.0) * r.square()) * (-kSqrt5 * r).exp();
}

/// The squared differences of the rows of Z, one matrix per input.
std::vector<ArrayXXd> squaredDifferences(const MatrixXd& Z) {
  std::vector<ArrayXXd> d2;
  const Eigen::Index n = Z.rows();
  for (Eigen::Index d = 0; d < Z.cols(); ++d) {
    ArrayXXd m(n, n);
    for (Eigen::Index j = 0; j < n; ++j) m.col(j) = (Z.col(d).array() - Z(j, d)).square();
    d2.push_back(std::move(m));
  }
  return d2;
}

ArrayXXd scaledDistance(const std::vector<ArrayXXd>& d2, const VectorXd& ell) {
  ArrayXXd r2 = ArrayXXd::Zero(d2.front().rows(), d2.front().cols());
  for (std::size_t d = 0; d < d2.size(); ++d)
    r2 += d2[d] / (ell[static_cast<Eigen::Index>(d)] * ell[static_cast<Eigen::Index>(d)]);
  return r2.sqrt();
}

/// One output's data for the likelihood, and the n x n work arrays each evaluation reuses (a
/// fresh allocation of that size per evaluation costs more than the evaluation itself).
struct Data {
  MatrixXd Z, H;
  VectorXd y;
  std::vector<ArrayXXd> d2;
  ArrayXXd r;
  MatrixXd A;
  Eigen::LLT<MatrixXd> llt;
};

/// The widest gap between the sorted distinct values of each column of Z.
std::vector<double> widestGaps(const MatrixXd& Z) {
  std::vector<double> out;
  for (Eigen::Index d = 0; d < Z.cols(); ++d) {
    std::vector<double> v(Z.col(d).data(), Z.col(d).data() + Z.rows());
    std::sort(v.begin(), v.end());
    double gap = 0;
    for (std::size_t i = 1; i < v.size(); ++i) gap = std::max(gap, v[i] - v[i - 1]);
    out.push_back(gap);
  }
  return out;
}

/// The profile log marginal likelihood at theta = (ln l, ln g).
double profileLikelihood(Data& D, const double* theta) {
  const Eigen::Index n = D.Z.rows(), dims = D.Z.cols();
  D.r.setZero(n, n);
  for (Eigen::Index d = 0; d < dims; ++d)
    D.r += D.d2[static_cast<std::size_t>(d)] * std::exp(-2 * theta[d]);
  D.r = D.r.sqrt();
  D.A = ((1 + kSqrt5 * D.r + (5.0 / 3.0) * D.r.square()) * (-kSqrt5 * D.r).exp()).matrix();
  D.A.diagonal().array() += std::exp(theta[dims]);
  D.llt.compute(D.A);
  if (D.llt.info() != Eigen::Success) return -1e300;
  const MatrixXd AiH = D.llt.solve(D.H);
  const VectorXd beta = (D.H.transpose() * AiH).ldlt().solve(AiH.transpose() * D.y);
  const VectorXd res = D.y - D.H * beta;
  const double s2 = std::max(res.dot(D.llt.solve(res)) / static_cast<double>(n), 1e-300);
  const double logDet = 2 * D.llt.matrixLLT().diagonal().array().log().sum();
  return -0.5 * static_cast<double>(n) * (std::log(s2) + 1 + kLn2Pi) - 0.5 * logDet;
}

struct Search {
  Data& data;
  double best = -std::numeric_limits<double>::infinity();
  std::vector<double> bestTheta;
};

double objective(unsigned n, const double* theta, double* /*grad: derivative-free*/, void* p) {
  auto& s = *static_cast<Search*>(p);
  const double L = profileLikelihood(s.data, theta);
  if (L > s.best) {
    s.best = L;
    s.bestTheta.assign(theta, theta + n);
  }
  return L;
}

/// Maximum likelihood over (ln l, ln g) from `starts` starts; the best point seen.
std::vector<double> maximiseLikelihood(Data& D, const SurrogateOptions& o, int output) {
  const auto dims = static_cast<unsigned>(D.Z.cols());
  std::vector<double> lb(dims + 1), ub(dims + 1, std::log(kMaxLength));
  const std::vector<double> gaps = widestGaps(D.Z);
  for (unsigned d = 0; d < dims; ++d) lb[d] = std::log(std::min(gaps[d], 0.5 * kMaxLength));
  lb[dims] = std::log(o.gp_min_noise);
  ub[dims] = std::log(kMaxNoiseRatio);
  Search s{D, -std::numeric_limits<double>::infinity(), {}};
  Uniform u(o.seed + 7919ull * static_cast<std::uint64_t>(output));
  for (int start = 0; start < std::max(1, o.gp_starts); ++start) {
    std::vector<double> x(dims + 1);
    for (unsigned d = 0; d < dims; ++d)
      x[d] = start == 0 ? std::log(kStartLength)
                        : std::log(kRandLengthLo) +
                              u() * (std::log(kRandLengthHi) - std::log(kRandLengthLo));
    x[dims] =
        start == 0
            ? std::log(std::max(kStartNoiseRatio, o.gp_min_noise))
            : std::log(std::max(kRandNoiseLo, o.gp_min_noise)) +
                  u() * (std::log(kRandNoiseHi) - std::log(std::max(kRandNoiseLo, o.gp_min_noise)));
    for (unsigned d = 0; d <= dims; ++d) x[d] = std::clamp(x[d], lb[d], ub[d]);
    nlopt::opt opt(nlopt::LN_BOBYQA, dims + 1);
    opt.set_lower_bounds(lb);
    opt.set_upper_bounds(ub);
    opt.set_max_objective(objective, &s);
    opt.set_xtol_rel(kXtolRel);
    opt.set_ftol_abs(kFtolAbs);
    opt.set_maxeval(kMaxEvaluationsPerStart);
    double f = 0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // NLopt may stop with "roundoff limited" near flat optima: the best point seen stands.
    }
  }
  if (s.bestTheta.empty())
    throw InputError("gp fit", "no point", "the likelihood could not be evaluated");
  return s.bestTheta;
}

}  // namespace

struct Surrogate_GaussianProcess::Output {
  MatrixXd Z;    ///< scaled inputs of the rows, n x D
  VectorXd y;    ///< ln t
  VectorXd ell;  ///< length scales
  double g = 0;  ///< noise ratio
  bool linear = true;
  Eigen::LLT<MatrixXd> llt;    ///< of A = K + g I
  LowerTriangularPanels Linv;  ///< L^-1 (A = L L^T): the sd by a triangular product, not a solve
  MatrixXd Zw;                 ///< Z with column d divided by ell_d: the kernel's distances
  VectorXd alpha, beta;        ///< A^-1 (y - H beta), GLS coefficients
  MatrixXd AiH;                ///< A^-1 H
  Eigen::LLT<MatrixXd> hah;    ///< of H^T A^-1 H
  MatrixXd hahInv;             ///< (H^T A^-1 H)^-1, at most 4 x 4: the variance's last term
  double s2 = 0;               ///< signal variance
  double logml = 0;

  static Output at(const MatrixXd& Z, const VectorXd& y, bool linear, const VectorXd& ell,
                   double g) {
    Output o;
    o.Z = Z;
    o.y = y;
    o.ell = ell;
    o.g = g;
    o.linear = linear;
    const Eigen::Index n = Z.rows();
    MatrixXd A = matern(scaledDistance(squaredDifferences(Z), ell)).matrix();
    A.diagonal().array() += g;
    o.llt.compute(A);
    if (o.llt.info() != Eigen::Success)
      throw InputError("gp fit", "covariance", "not positive definite (duplicate rows?)");
    o.Linv = LowerTriangularPanels(o.llt.matrixL().solve(MatrixXd::Identity(n, n)));
    o.Zw = Z * ell.cwiseInverse().asDiagonal();
    const MatrixXd H = designMatrix(Z, linear);
    o.AiH = o.llt.solve(H);
    o.hah.compute(H.transpose() * o.AiH);
    o.hahInv = o.hah.solve(MatrixXd::Identity(H.cols(), H.cols()));
    o.beta = o.hah.solve(o.AiH.transpose() * y);
    const VectorXd res = y - H * o.beta;
    o.alpha = o.llt.solve(res);
    o.s2 = std::max(res.dot(o.alpha) / static_cast<double>(n), 1e-300);
    const double logDet = 2 * o.llt.matrixLLT().diagonal().array().log().sum();
    o.logml = -0.5 * static_cast<double>(n) * (std::log(o.s2) + 1 + kLn2Pi) - 0.5 * logDet;
    return o;
  }

  /// The kernel vector from z (the scaled varying inputs) to the rows, into k (n values).
  void kernelTo(const double* z, VectorXd& k) const {
    k.resize(Z.rows());
    std::array<double, kFlowInputs> zw{};
    for (Eigen::Index d = 0; d < Z.cols(); ++d) zw[static_cast<std::size_t>(d)] = z[d] / ell[d];
    matern52Vector(Zw.data(), Z.rows(), static_cast<int>(Z.cols()), zw.data(), k.data());
  }

  /// h(z): 1, then z for a linear mean.
  double h(const double* z, Eigen::Index c) const { return c == 0 ? 1.0 : z[c - 1]; }

  double mean(const VectorXd& z) const {
    VectorXd k;
    kernelTo(z.data(), k);
    double m = k.dot(alpha);
    for (Eigen::Index c = 0; c < beta.size(); ++c) m += h(z.data(), c) * beta[c];
    return m;
  }

  /// Mean and sd of ln t at z; k is the kernel vector's storage (no allocation once sized).
  std::pair<double, double> meanAndSd(const double* z, VectorXd& k) const {
    kernelTo(z, k);
    double m = k.dot(alpha);
    const Eigen::Index p = beta.size();  // 1, or 1 + D for a linear mean
    std::array<double, kFlowInputs + 1> u{};
    for (Eigen::Index c = 0; c < p; ++c) {
      m += h(z, c) * beta[c];
      u[static_cast<std::size_t>(c)] = h(z, c) - AiH.col(c).dot(k);
    }
    double uHu = 0;  // u^T (H^T A^-1 H)^-1 u
    for (Eigen::Index c = 0; c < p; ++c)
      for (Eigen::Index e = 0; e < p; ++e)
        uHu += u[static_cast<std::size_t>(c)] * hahInv(c, e) * u[static_cast<std::size_t>(e)];
    const double kAk = Linv.squaredNormOfProduct(k.data());  // k^T A^-1 k = |L^-1 k|^2
    const double var = s2 * std::max(1 + g - kAk + uHu, g);
    return {m, std::sqrt(var)};
  }
};

Surrogate_GaussianProcess::Surrogate_GaussianProcess(const FlowTimeSamples& samples,
                                                     const SurrogateOptions& options)
    : options_(options) {
  setUp(samples);
  for (int k = 0; k < kFlowOutputs; ++k) {
    const auto& rows = rows_[static_cast<std::size_t>(k)];
    const OutputScaling& sc = scaling_[static_cast<std::size_t>(k)];
    if (rows.size() < 3 || sc.dims.empty()) continue;
    Data D;
    D.Z.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(sc.dims.size()));
    D.y.resize(D.Z.rows());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const FlowInputs z = sc.scaled(samples_.x[rows[i]]);
      for (std::size_t d = 0; d < sc.dims.size(); ++d)
        D.Z(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d)) = z[d];
      D.y[static_cast<Eigen::Index>(i)] = std::log(*samples_.y[rows[i]][k]);
    }
    const bool linear = options_.gp_linear_mean && rows.size() >= sc.dims.size() + 3;
    D.H = designMatrix(D.Z, linear);
    D.d2 = squaredDifferences(D.Z);
    const std::vector<double> theta = maximiseLikelihood(D, options_, k);
    VectorXd ell(D.Z.cols());
    for (Eigen::Index d = 0; d < ell.size(); ++d)
      ell[d] = std::exp(theta[static_cast<std::size_t>(d)]);
    finish(k, std::make_shared<const Output>(
                  Output::at(D.Z, D.y, linear, ell, std::exp(theta.back()))));
  }
}

Surrogate_GaussianProcess::Surrogate_GaussianProcess(
    const FlowTimeSamples& samples,
    const std::array<std::optional<Hyperparameters>, kFlowOutputs>& fixed,
    const SurrogateOptions& options)
    : options_(options) {
  setUp(samples);
  for (int k = 0; k < kFlowOutputs; ++k) {
    const auto& hp = fixed[static_cast<std::size_t>(k)];
    const auto& rows = rows_[static_cast<std::size_t>(k)];
    const OutputScaling& sc = scaling_[static_cast<std::size_t>(k)];
    if (!hp || rows.size() < 2 || sc.dims.empty()) continue;
    if (hp->log_length_scales.size() != sc.dims.size())
      throw InputError(
          "gp hyperparameters", std::to_string(hp->log_length_scales.size()),
          "one length scale per varying input (" + std::to_string(sc.dims.size()) + ")");
    MatrixXd Z(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(sc.dims.size()));
    VectorXd y(Z.rows()), ell(Z.cols());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const FlowInputs z = sc.scaled(samples_.x[rows[i]]);
      for (std::size_t d = 0; d < sc.dims.size(); ++d)
        Z(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d)) = z[d];
      y[static_cast<Eigen::Index>(i)] = std::log(*samples_.y[rows[i]][k]);
    }
    for (Eigen::Index d = 0; d < ell.size(); ++d)
      ell[d] = std::exp(hp->log_length_scales[static_cast<std::size_t>(d)]);
    const bool linear = options_.gp_linear_mean && rows.size() >= sc.dims.size() + 3;
    finish(k, std::make_shared<const Output>(
                  Output::at(Z, y, linear, ell, std::exp(hp->log_noise_ratio))));
  }
}

void Surrogate_GaussianProcess::setUp(const FlowTimeSamples& samples) {
  samples_ = samples;
  source_ = samples.source;
  description_ = samples.description;
  ranges_ = regressionInputRanges(samples);
  for (int k = 0; k < kFlowOutputs; ++k) {
    const auto i = static_cast<std::size_t>(k);
    rows_[i] = samples.rowsOf(k);
    scaling_[i] = OutputScaling::of(samples, rows_[i]);
  }
}

void Surrogate_GaussianProcess::finish(int k, std::shared_ptr<const Output> out) {
  const Output& o = *out;
  OutputFit& f = fits_[static_cast<std::size_t>(k)];
  f.fitted = true;
  f.rows = static_cast<int>(o.y.size());
  const OutputScaling& sc = scaling_[static_cast<std::size_t>(k)];
  output_ranges_[static_cast<std::size_t>(k)] = sc.ranges;
  for (std::size_t d = 0; d < sc.dims.size(); ++d)
    f.parameters.push_back({std::string("length_scale_") + flowInputNames()[sc.dims[d]] + "_scaled",
                            o.ell[static_cast<Eigen::Index>(d)]});
  f.parameters.push_back({"signal_sd_ln_t", std::sqrt(o.s2)});
  f.parameters.push_back({"noise_sd_ln_t", std::sqrt(o.s2 * o.g)});
  f.parameters.push_back({"mean_constant_ln_s", o.beta[0]});
  if (o.linear)
    for (std::size_t d = 0; d < sc.dims.size(); ++d)
      f.parameters.push_back({std::string("mean_slope_") + flowInputNames()[sc.dims[d]] + "_scaled",
                              o.beta[static_cast<Eigen::Index>(d + 1)]});
  f.log_marginal_likelihood = o.logml;
  // Closed-form leave-one-out (Dubrule 1983): residual_i = alpha_i / Q_ii.
  const Eigen::Index n = o.y.size();
  const MatrixXd Ainv = o.llt.solve(MatrixXd::Identity(n, n));
  const MatrixXd C = o.AiH * o.hah.solve(o.AiH.transpose());
  std::vector<double> pred, obs;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double q = Ainv(i, i) - C(i, i);
    pred.push_back(std::exp(o.y[i] - o.alpha[i] / q));
    obs.push_back(std::exp(o.y[i]));
  }
  f.loo = summariseErrors(pred, obs, true);
  out_[static_cast<std::size_t>(k)] = std::move(out);
}

std::optional<std::pair<double, double>> Surrogate_GaussianProcess::predictLog(
    int k, const FlowInputs& q) const {
  const auto& o = out_[static_cast<std::size_t>(k)];
  if (!o) return std::nullopt;
  VectorXd kernel;
  return o->meanAndSd(scaling_[static_cast<std::size_t>(k)].scaled(q).data(), kernel);
}

std::optional<Surrogate_GaussianProcess::Hyperparameters>
Surrogate_GaussianProcess::hyperparameters(int k) const {
  const auto& o = out_[static_cast<std::size_t>(k)];
  if (!o) return std::nullopt;
  Hyperparameters h;
  for (Eigen::Index d = 0; d < o->ell.size(); ++d)
    h.log_length_scales.push_back(std::log(o->ell[d]));
  h.log_noise_ratio = std::log(o->g);
  return h;
}

std::vector<double> Surrogate_GaussianProcess::leaveOneOutByRefit(int k) const {
  const auto& o = out_[static_cast<std::size_t>(k)];
  std::vector<double> out;
  if (!o) return out;
  const Eigen::Index n = o->y.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto [Z, y] = withoutRow(o->Z, o->y, i);
    const Output without = Output::at(Z, y, o->linear, o->ell, o->g);
    out.push_back(std::exp(without.mean(o->Z.row(i).transpose())));
  }
  return out;
}

FlowTimePrediction Surrogate_GaussianProcess::predict(double eta, double rho, double tau) const {
  const FlowInputs q = checkedQuery(eta, rho, tau);
  FlowTimePrediction p = blankPrediction(q);
  p.uncertainty_known = true;
  VectorXd kernel;  // one buffer for every output's kernel vector
  for (int k = 0; k < kFlowOutputs; ++k) {
    const auto& o = out_[static_cast<std::size_t>(k)];
    if (!o) continue;
    const FlowInputs z = scaling_[static_cast<std::size_t>(k)].scaled(q);
    const auto [m, s] = o->meanAndSd(z.data(), kernel);
    const double v = s * s;
    setPrediction(p, k, std::exp(m), std::exp(m + 0.5 * v) * std::sqrt(std::expm1(v)));
  }
  return p;
}

}  // namespace sccmix::core

#include "StrengthFit_NLopt.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <nlopt.hpp>

#include "Errors.h"

namespace sccmix::core {

namespace {

/// A parameter counts as at its bound within this share of its range.
constexpr double kAtBoundShare = 1e-6;

struct Problem {
  const StrengthModel& model;
  const std::vector<StrengthSample>& samples;
  std::vector<double> p;  ///< all parameters; the free ones are overwritten
  const std::vector<size_t>& free;
  int evaluations = 0;
};

double ssr(unsigned n, const double* y, double* grad, void* data) {
  auto& pr = *static_cast<Problem*>(data);
  ++pr.evaluations;
  for (unsigned j = 0; j < n; ++j) pr.p[pr.free[j]] = y[j];
  double s = 0;
  if (grad) std::fill(grad, grad + n, 0.0);
  std::vector<double> g;
  for (const auto& smp : pr.samples) {
    const double r = pr.model.cubeStrengthMpa(smp.composition, pr.p, grad ? &g : nullptr) -
                     smp.cube_strength_mpa;
    s += r * r;
    if (grad)
      for (unsigned j = 0; j < n; ++j) grad[j] += 2 * r * g[pr.free[j]];
  }
  return s;
}

double sumOfSquares(const StrengthModel& m, const std::vector<StrengthSample>& samples,
                    const std::vector<double>& p) {
  double s = 0;
  for (const auto& smp : samples) {
    const double r = m.cubeStrengthMpa(smp.composition, p) - smp.cube_strength_mpa;
    s += r * r;
  }
  return s;
}

}  // namespace

StrengthFit_NLopt::StrengthFit_NLopt(const StrengthModel& model,
                                     std::vector<StrengthParameter> parameters)
    : model_(model), params_(std::move(parameters)) {
  const auto defaults = model_.defaultParameters();
  if (params_.size() != defaults.size())
    throw InputError(model_.id() + ".parameters", std::to_string(params_.size()) + " parameters",
                     "the model has " + std::to_string(defaults.size()));
  for (size_t i = 0; i < params_.size(); ++i) {
    const auto& q = params_[i];
    const std::string f = model_.id() + ".parameters." + q.name;
    if (q.name != defaults[i].name)
      throw InputError(f, "\"" + q.name + "\"", "expected \"" + defaults[i].name + "\" here");
    if (!(q.min <= q.value && q.value <= q.max) || !std::isfinite(q.value))
      throw InputError(f, formatNumber(q.value),
                       "must lie in [" + formatNumber(q.min) + ", " + formatNumber(q.max) + "]");
    if (q.fit) free_.push_back(i);
  }
}

void StrengthFit_NLopt::validate(const std::vector<StrengthSample>& samples) const {
  if (samples.size() < free_.size() + 1)
    throw InputError("strength fit", std::to_string(samples.size()) + " mixes",
                     "needs at least " + std::to_string(free_.size() + 1) + " for " +
                         std::to_string(free_.size()) + " fitted parameters");
  for (const auto& s : samples)
    if (!(s.cube_strength_mpa > 0))
      throw InputError(s.id + ".cube_strength_mpa", formatNumber(s.cube_strength_mpa),
                       "must be > 0 MPa");
}

std::vector<std::vector<double>> StrengthFit_NLopt::starts(
    const std::vector<StrengthSample>& samples) const {
  const size_t scale = model_.scaleParameter();
  std::vector<size_t> grid;  // the free parameters other than the scale
  for (size_t i : free_)
    if (i != scale) grid.push_back(i);
  const size_t nShares = std::size(kStartShares);
  size_t count = 1;
  for (size_t k = 0; k < grid.size(); ++k) count *= nShares;
  std::vector<std::vector<double>> out;
  for (size_t c = 0; c < count; ++c) {
    std::vector<double> p;
    for (const auto& q : params_) p.push_back(q.value);
    size_t code = c;
    for (size_t i : grid) {
      p[i] = params_[i].min + kStartShares[code % nShares] * (params_[i].max - params_[i].min);
      code /= nShares;
    }
    if (std::find(free_.begin(), free_.end(), scale) != free_.end()) {
      // f = scale x g: the least-squares scale is sum g y / sum g^2.
      std::vector<double> unit = p;
      unit[scale] = 1.0;
      double gy = 0, gg = 0;
      for (const auto& s : samples) {
        const double g = model_.cubeStrengthMpa(s.composition, unit);
        gy += g * s.cube_strength_mpa;
        gg += g * g;
      }
      if (gg > 0) p[scale] = std::clamp(gy / gg, params_[scale].min, params_[scale].max);
    }
    out.push_back(p);
  }
  return out;
}

std::vector<double> StrengthFit_NLopt::solve(const std::vector<StrengthSample>& samples,
                                             int* evaluations) const {
  validate(samples);
  std::vector<double> best;
  double bestSsr = std::numeric_limits<double>::infinity();
  const unsigned n = static_cast<unsigned>(free_.size());
  for (const auto& p0 : starts(samples)) {
    std::vector<double> p = p0;
    if (n > 0) {
      Problem pr{model_, samples, p0, free_};
      std::vector<double> y(n), lb(n), ub(n);
      for (unsigned j = 0; j < n; ++j) {
        y[j] = p0[free_[j]];
        lb[j] = params_[free_[j]].min;
        ub[j] = params_[free_[j]].max;
      }
      nlopt::opt opt(nlopt::LD_SLSQP, n);
      opt.set_lower_bounds(lb);
      opt.set_upper_bounds(ub);
      opt.set_min_objective(ssr, &pr);
      opt.set_xtol_rel(kXtolRel);
      opt.set_maxeval(kMaxEvaluations);
      double f = 0;
      try {
        opt.optimize(y, f);
      } catch (const std::exception&) {
        // Round-off limited: y holds the last point, judged by its SSR below.
      }
      for (unsigned j = 0; j < n; ++j) p[free_[j]] = std::clamp(y[j], lb[j], ub[j]);
      if (evaluations) *evaluations += pr.evaluations;
    }
    const double s = sumOfSquares(model_, samples, p);
    if (s < bestSsr) {
      bestSsr = s;
      best = p;
    }
  }
  return best;
}

StrengthFitResult StrengthFit_NLopt::fit(const std::vector<StrengthSample>& samples) const {
  StrengthFitResult r;
  const std::vector<double> p = solve(samples, &r.evaluations);
  r.parameters = params_;
  for (size_t i = 0; i < p.size(); ++i) r.parameters[i].value = p[i];
  const size_t n = samples.size();
  r.standard_errors.assign(p.size(), std::numeric_limits<double>::quiet_NaN());
  r.at_bound.assign(p.size(), false);
  std::vector<size_t> q;  // fitted, not at a bound
  for (size_t i : free_) {
    const double tol = kAtBoundShare * (params_[i].max - params_[i].min);
    r.at_bound[i] = p[i] <= params_[i].min + tol || p[i] >= params_[i].max - tol;
    if (!r.at_bound[i]) q.push_back(i);
  }
  double ss = 0;
  Eigen::MatrixXd J(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(q.size()));
  std::vector<double> g;
  for (size_t k = 0; k < n; ++k) {
    const double f = model_.cubeStrengthMpa(samples[k].composition, p, &g);
    r.predicted_mpa.push_back(f);
    r.residuals_mpa.push_back(f - samples[k].cube_strength_mpa);
    ss += r.residuals_mpa.back() * r.residuals_mpa.back();
    for (size_t j = 0; j < q.size(); ++j)
      J(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) = g[q[j]];
  }
  StrengthFitSummary& s = r.summary;
  s.mixes = static_cast<int>(n);
  s.rms_mpa = std::sqrt(ss / static_cast<double>(n));
  const double dof = static_cast<double>(n) - static_cast<double>(q.size());
  s.residual_sd_mpa = dof > 0 ? std::sqrt(ss / dof) : std::numeric_limits<double>::quiet_NaN();
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(JtJ);
  if (!q.empty() && lu.isInvertible() && dof > 0) {
    const Eigen::MatrixXd C = s.residual_sd_mpa * s.residual_sd_mpa * lu.inverse();
    s.covariance.assign(q.size(), std::vector<double>(q.size()));
    for (size_t a = 0; a < q.size(); ++a) {
      s.covariance_parameters.push_back(params_[q[a]].name);
      r.standard_errors[q[a]] =
          std::sqrt(C(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(a)));
      for (size_t b = 0; b < q.size(); ++b)
        s.covariance[a][b] = C(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
    }
  }
  s.min_cube_strength_mpa = std::numeric_limits<double>::infinity();
  s.max_cube_strength_mpa = -std::numeric_limits<double>::infinity();
  for (const auto& smp : samples) {
    s.min_cube_strength_mpa = std::min(s.min_cube_strength_mpa, smp.cube_strength_mpa);
    s.max_cube_strength_mpa = std::max(s.max_cube_strength_mpa, smp.cube_strength_mpa);
  }
  // Leave one out: each mix predicted by the fit on the others.
  double loo = 0;
  for (size_t k = 0; k < n; ++k) {
    std::vector<StrengthSample> rest;
    for (size_t i = 0; i < n; ++i)
      if (i != k) rest.push_back(samples[i]);
    double e = std::numeric_limits<double>::quiet_NaN();
    double f = e;
    if (rest.size() >= free_.size() + 1) {
      f = model_.cubeStrengthMpa(samples[k].composition, solve(rest, &r.evaluations));
      e = f - samples[k].cube_strength_mpa;
    }
    r.loo_predicted_mpa.push_back(f);
    r.loo_errors_mpa.push_back(e);
    loo += e * e;
  }
  s.loo_rms_mpa = std::sqrt(loo / static_cast<double>(n));
  return r;
}

}  // namespace sccmix::core

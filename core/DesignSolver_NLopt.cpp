#include "DesignSolver_NLopt.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <utility>

namespace sccmix::core {

namespace {

DesignSolverInfo infoOf(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
      return DesignSolverInfo::Success;
    case nlopt::MAXEVAL_REACHED:
    case nlopt::MAXTIME_REACHED:
      return DesignSolverInfo::NoConvergence;
    case nlopt::INVALID_ARGS:
      return DesignSolverInfo::InvalidInput;
    default:
      return DesignSolverInfo::NumericalIssue;
  }
}

}  // namespace

DesignSolver_NLopt::DesignSolver_NLopt(const DesignProblem& problem, DesignAim aim,
                                       std::vector<SuspensionLaw> laws, std::vector<double> lb,
                                       std::vector<double> ub, double ln_lo, double ln_hi)
    : p_(problem),
      aim_(aim),
      laws_(std::move(laws)),
      lb_(std::move(lb)),
      ub_(std::move(ub)),
      lnLo_(ln_lo),
      lnHi_(ln_hi),
      lnTarget_(std::log(problem.target())),
      fdStep_(problem.request().fd_step),
      viscosityConstraints_(aim == DesignAim::Objective),
      volumeConstraint_(aim != DesignAim::HitVolume),
      strengthConstraint_(aim == DesignAim::Objective && problem.hasStrengthConstraint()) {
  rows_.push_back(p_.psUpperRow());
  rows_.push_back(p_.psLowerRow());
  if (aim == DesignAim::Objective || aim == DesignAim::HitViscosity)
    for (size_t i = 0; i < laws_.size(); ++i) rows_.push_back(p_.branchRow(i, laws_[i]));
}

unsigned DesignSolver_NLopt::inequalities() const {
  return static_cast<unsigned>((viscosityConstraints_ ? 2 : 0) + (strengthConstraint_ ? 1 : 0) +
                               rows_.size());
}

std::vector<double> DesignSolver_NLopt::toX(const double* y) const {
  const auto& v = p_.vars();
  std::vector<double> x(v.size());
  for (size_t j = 0; j < v.size(); ++j) x[j] = y[j] * v[j].scale;
  return x;
}

void DesignSolver_NLopt::lnEtaGradient(const std::vector<double>& x, double ln_eta_x, double weight,
                                       double* grad) const {
  const auto& v = p_.vars();
  for (size_t j = 0; j < x.size(); ++j) {
    std::vector<double> xh = x;
    xh[j] += fdStep_ * v[j].scale;
    grad[j] = weight * (p_.lnEta(xh.data(), laws_) - ln_eta_x) / fdStep_;
  }
}

void DesignSolver_NLopt::strengthGradient(const std::vector<double>& x, double f_x,
                                          double* grad) const {
  const auto& v = p_.vars();
  for (size_t j = 0; j < x.size(); ++j) {
    std::vector<double> xh = x;
    xh[j] += fdStep_ * v[j].scale;
    grad[j] = -(p_.cubeStrength(xh.data()) - f_x) / (fdStep_ * kStrengthUnitMpa);
  }
}

double DesignSolver_NLopt::objectiveCb(unsigned n, const double* y, double* grad, void* data) {
  auto& s = *static_cast<DesignSolver_NLopt*>(data);
  ++s.iterations_;
  const auto& v = s.p_.vars();
  const std::vector<double> x = s.toX(y);
  if (s.aim_ == DesignAim::Objective) {
    std::vector<double> gx(n);
    const double f = s.p_.objective(x.data(), grad ? gx.data() : nullptr);
    if (grad)
      for (unsigned j = 0; j < n; ++j) grad[j] = gx[j] * v[j].scale;
    return f;
  }
  if (s.aim_ == DesignAim::MaxStrength) {
    const double f = s.p_.cubeStrength(x.data());
    if (grad) {  // d(-f/unit) = d(min - f)/unit
      std::vector<double> g(n);
      s.strengthGradient(x, f, g.data());
      for (unsigned j = 0; j < n; ++j) grad[j] = g[j];
    }
    return -f / kStrengthUnitMpa;
  }
  if (s.aim_ == DesignAim::HitVolume) {
    const double r = s.p_.volume(x.data()) - s.p_.volumeTarget();
    if (grad)
      for (unsigned j = 0; j < n; ++j)
        grad[j] = 2 * r * s.p_.aVol()[j] * v[j].scale * kHitVolumeWeight;
    return r * r * kHitVolumeWeight;
  }
  // HitViscosity: (ln eta - ln target)^2.
  const double l0 = s.p_.lnEta(x.data(), s.laws_);
  const double r = l0 - s.lnTarget_;
  if (grad) s.lnEtaGradient(x, l0, 2 * r, grad);
  return r * r;
}

void DesignSolver_NLopt::inequalityCb(unsigned /*m*/, double* result, unsigned n, const double* y,
                                      double* grad, void* data) {
  const auto& s = *static_cast<const DesignSolver_NLopt*>(data);
  const auto& v = s.p_.vars();
  const std::vector<double> x = s.toX(y);
  unsigned k = 0;
  if (s.viscosityConstraints_) {  // ln_lo <= ln eta <= ln_hi
    const double l0 = s.p_.lnEta(x.data(), s.laws_);
    result[0] = l0 - s.lnHi_;
    result[1] = s.lnLo_ - l0;
    if (grad) {
      s.lnEtaGradient(x, l0, 1.0, grad);
      for (unsigned j = 0; j < n; ++j) grad[1 * n + j] = -grad[j];
    }
    k = 2;
  }
  if (s.strengthConstraint_) {  // f_cm(x) >= min
    const double f = s.p_.cubeStrength(x.data());
    result[k] = (s.p_.minCubeStrength() * (1 + kStrengthInset) - f) / kStrengthUnitMpa;
    if (grad) s.strengthGradient(x, f, grad + k * n);
    ++k;
  }
  for (const auto& row : s.rows_) {
    result[k] = s.p_.dot(row, x.data());
    if (grad)
      for (unsigned j = 0; j < n; ++j) grad[k * n + j] = row[j] * v[j].scale;
    ++k;
  }
}

double DesignSolver_NLopt::volumeCb(unsigned n, const double* y, double* grad, void* data) {
  const auto& s = *static_cast<const DesignSolver_NLopt*>(data);
  const auto& v = s.p_.vars();
  const std::vector<double> x = s.toX(y);
  if (grad)
    for (unsigned j = 0; j < n; ++j) grad[j] = s.p_.aVol()[j] * v[j].scale;
  return s.p_.volume(x.data()) - s.p_.volumeTarget();
}

std::vector<double> DesignSolver_NLopt::solve(const std::vector<double>& x0, int max_evaluations,
                                              DesignAlgorithm algorithm) {
  const auto& v = p_.vars();
  const unsigned n = static_cast<unsigned>(v.size());
  std::vector<double> y(n), lb(n), ub(n);
  for (unsigned j = 0; j < n; ++j) {
    lb[j] = lb_[j] / v[j].scale;
    ub[j] = ub_[j] / v[j].scale;
    y[j] = std::clamp(x0[j] / v[j].scale, lb[j], ub[j]);
  }
  nlopt::opt opt(algorithm == DesignAlgorithm::SLSQP ? nlopt::LD_SLSQP : nlopt::LN_COBYLA, n);
  opt.set_lower_bounds(lb);
  opt.set_upper_bounds(ub);
  opt.set_min_objective(objectiveCb, this);
  const unsigned m = inequalities();
  if (m > 0)
    opt.add_inequality_mconstraint(inequalityCb, this, std::vector<double>(m, kConstraintTol));
  if (volumeConstraint_) opt.add_equality_constraint(volumeCb, this, kConstraintTol);
  opt.set_xtol_rel(kXtolRel);
  // No ftol: NLopt's SLSQP stops on a stalled objective even while still infeasible.
  opt.set_ftol_abs(0.0);
  opt.set_maxeval(max_evaluations);
  iterations_ = 0;
  double f = 0;
  try {
    opt.optimize(y, f);
  } catch (const std::exception&) {
    // Round-off limited or failed: y holds the last point, which the caller checks.
  }
  info_ = infoOf(opt.last_optimize_result());
  error_ = opt.last_optimum_value();
  std::vector<double> x(n);
  for (unsigned j = 0; j < n; ++j) x[j] = std::clamp(y[j], lb[j], ub[j]) * v[j].scale;
  return x;
}

}  // namespace sccmix::core

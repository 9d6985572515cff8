#pragma once
// core::DesignSolver_NLopt: one local solve of a DesignProblem with NLopt
// (LD_SLSQP or LN_COBYLA) on the masses scaled by their upper bounds,
// y = x / scale. Volume, paste/solids and the phases' law rows are linear in
// the masses and get exact gradients; ln(eta_NF) and, with a strength
// constraint, the predicted strength get forward-difference gradients (step
// `fd_step` of the request, in y); the objectives have exact gradients. Like Eigen's iterative
// solvers, it reports info(), iterations() and error() of the last solve.
#include <vector>

#include "DesignProblem.h"
#include "Viscosity_GhanbariKarihaloo2009.h"

namespace sccmix::core {

/// What a local solve minimises, and under which constraints.
enum class DesignAim {
  Objective,     ///< the objective; viscosity band, volume, paste/solids and law rows
  HitViscosity,  ///< (ln eta - ln target)^2; volume, paste/solids and law rows
  HitVolume,     ///< kHitVolumeWeight (V - 1 m3)^2; bounds and paste/solids only
  MaxStrength,   ///< -f_cm / kStrengthUnitMpa; volume and paste/solids (diagnosis)
};

enum class DesignAlgorithm { SLSQP, COBYLA };

/// How the last solve ended (as Eigen's ComputationInfo).
enum class DesignSolverInfo {
  Success,         ///< a stopping tolerance was met
  NoConvergence,   ///< the evaluation budget ran out
  NumericalIssue,  ///< round-off limited, or NLopt failed
  InvalidInput,    ///< NLopt rejected the set-up
};

class DesignSolver_NLopt {
 public:
  /// A solve of `problem` with phase i on law laws[i], masses within
  /// [lb, ub] (kg/m3) and, for DesignAim::Objective, ln eta within
  /// [ln_lo, ln_hi] (ln Pa s).
  DesignSolver_NLopt(const DesignProblem& problem, DesignAim aim, std::vector<SuspensionLaw> laws,
                     std::vector<double> lb, std::vector<double> ub, double ln_lo = 0,
                     double ln_hi = 0);

  /// Runs `algorithm` from x0 (clipped to the bounds) for at most
  /// max_evaluations; returns the last point, clipped to the bounds. A
  /// failed run still returns its last point: the caller checks it.
  std::vector<double> solve(const std::vector<double>& x0, int max_evaluations,
                            DesignAlgorithm algorithm);

  DesignSolverInfo info() const { return info_; }
  /// Objective evaluations of the last solve.
  int iterations() const { return iterations_; }
  /// The aim's value where the last solve stopped (for the hit aims, the
  /// squared residual).
  double error() const { return error_; }

  /// Relative weight of the volume residual's square in DesignAim::HitVolume.
  static constexpr double kHitVolumeWeight = 100.0;
  /// NLopt's tolerance on every constraint (in its own unit: ln Pa s, m3).
  static constexpr double kConstraintTol = 1e-10;
  /// NLopt's relative tolerance on the scaled masses.
  static constexpr double kXtolRel = 1e-10;
  /// MPa per unit of the strength constraint (min - f_cm) / unit <= 0.
  static constexpr double kStrengthUnitMpa = 10.0;
  /// The solver aims this share above the strength limit, so that the
  /// library's re-check (f_cm >= limit) passes.
  static constexpr double kStrengthInset = 1e-7;

 private:
  static double objectiveCb(unsigned n, const double* y, double* grad, void* data);
  static void inequalityCb(unsigned m, double* result, unsigned n, const double* y, double* grad,
                           void* data);
  static double volumeCb(unsigned n, const double* y, double* grad, void* data);
  /// The masses of the scaled point y.
  std::vector<double> toX(const double* y) const;
  /// Forward-difference gradient of ln eta in y at masses x, where it is
  /// ln_eta_x: grad[j] = weight (ln eta(x + h scale_j e_j) - ln_eta_x) / h.
  void lnEtaGradient(const std::vector<double>& x, double ln_eta_x, double weight,
                     double* grad) const;
  /// Forward-difference gradient in y of the strength row (min - f_cm(x)) / kStrengthUnitMpa.
  void strengthGradient(const std::vector<double>& x, double f_x, double* grad) const;
  unsigned inequalities() const;

  const DesignProblem& p_;
  DesignAim aim_;
  std::vector<SuspensionLaw> laws_;
  std::vector<double> lb_, ub_;  ///< masses, kg/m3
  double lnLo_, lnHi_, lnTarget_;
  double fdStep_;
  bool viscosityConstraints_, volumeConstraint_, strengthConstraint_;
  std::vector<std::vector<double>> rows_;  ///< linear inequalities, row . x <= 0
  DesignSolverInfo info_ = DesignSolverInfo::Success;
  int iterations_ = 0;
  double error_ = 0;
};

}  // namespace sccmix::core

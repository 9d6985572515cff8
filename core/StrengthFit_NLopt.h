#pragma once
// core::StrengthFit_NLopt: least-squares calibration of a strength model
// (Strength.h) on mixes of measured cube strength, with NLopt.
//
//   minimise SSR(p) = sum_i (f(c_i; p) - y_i)^2 over the parameters with fit = true,
//   each within its [min, max]; the others held at their value.
//
// NLopt LD_SLSQP with the models' exact gradients, from a fixed grid of start
// points (each free efficiency factor at kStartShares of its range, the scale
// K or A by its closed-form least-squares value at those factors), so that the
// result is the best of several local minima and the same from run to run.
//
// Statistics (n mixes, q fitted parameters not at a bound):
//   rms = sqrt(SSR / n);  s = sqrt(SSR / (n - q));
//   C = s^2 (J' J)^-1 over those q parameters (J the Jacobian of the
//   predictions), their standard errors sqrt(C_jj); a parameter at a bound
//   has no standard error and is held at the bound in C;
//   leave-one-out: for each mix, the fit on the others predicts it; loo_rms is
//   the RMS of those prediction errors.
#include <string>
#include <vector>

#include "Strength.h"

namespace sccmix::core {

/// One calibration mix.
struct StrengthSample {
  std::string id;
  StrengthComposition composition;
  double cube_strength_mpa = 0;  ///< measured, mean 28-day cube strength
};

struct StrengthFitResult {
  std::vector<StrengthParameter> parameters;  ///< fitted values
  std::vector<double> standard_errors;        ///< per parameter; NaN where not fitted or at a bound
  std::vector<bool> at_bound;
  StrengthFitSummary summary;
  std::vector<double> predicted_mpa;      ///< per sample, by the fit on all
  std::vector<double> residuals_mpa;      ///< predicted - measured
  std::vector<double> loo_predicted_mpa;  ///< per sample, by the fit without it
  std::vector<double> loo_errors_mpa;     ///< loo_predicted - measured
  int evaluations = 0;
};

class StrengthFit_NLopt {
 public:
  /// Fits `model` on `samples` from `parameters` (names, bounds, fit flags).
  /// Throws InputError for fewer samples than free parameters + 1, bad bounds
  /// or a measured strength <= 0.
  StrengthFit_NLopt(const StrengthModel& model, std::vector<StrengthParameter> parameters);

  StrengthFitResult fit(const std::vector<StrengthSample>& samples) const;

  /// The least-squares parameters on `samples` alone (no statistics).
  std::vector<double> solve(const std::vector<StrengthSample>& samples,
                            int* evaluations = nullptr) const;

  /// Shares of a factor's range the start points take.
  static constexpr double kStartShares[] = {0.02, 0.1, 0.3, 0.6};
  static constexpr double kXtolRel = 1e-12;
  static constexpr int kMaxEvaluations = 3000;

 private:
  void validate(const std::vector<StrengthSample>& samples) const;
  std::vector<std::vector<double>> starts(const std::vector<StrengthSample>& samples) const;

  const StrengthModel& model_;
  std::vector<StrengthParameter> params_;
  std::vector<size_t> free_;  ///< indices of the fitted parameters
};

}  // namespace sccmix::core

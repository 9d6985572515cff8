#pragma once
// Quadratic response surface of the flow times (Box & Wilson 1951), the baseline of the
// Gaussian process: per output, by least squares,
//   ln t = b0 + sum_d b_d z_d + sum_{d <= e} b_de z_d z_e + eps,   eps ~ N(0, s^2),
// on the same scaled inputs z as Surrogate_GaussianProcess (varying inputs only). With
// fewer rows than the full surface's terms the cross and then the square terms are left out.
// Standard error of a prediction (a new run): s sqrt(1 + h^T (H^T H)^-1 h),
// s^2 = RSS / (n - p); unknown when n = p. Leave-one-out in closed form (the PRESS residuals):
// y_i - y_hat_-i = e_i / (1 - h_ii), h_ii the leverages.
#include <array>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "FlowTimeSurrogate.h"

namespace sccmix::core {

class Surrogate_Quadratic : public FlowTimeSurrogate {
 public:
  explicit Surrogate_Quadratic(const FlowTimeSamples& samples);

  std::string model() const override { return "quadratic"; }
  FlowTimePrediction predict(double plastic_viscosity_pa_s, double density_kg_m3,
                             double yield_stress_pa) const override;
  const std::array<OutputFit, kFlowOutputs>& fits() const override { return fits_; }

  /// Mean of ln t of output k at q and its standard error (nullopt sd: no residual freedom).
  std::optional<std::pair<double, std::optional<double>>> predictLog(int k,
                                                                     const FlowInputs& q) const;
  /// Leave-one-out predictions of output k in s by refitting without each row.
  std::vector<double> leaveOneOutByRefit(int k) const;

  struct Output;

 private:
  /// Output k's varying inputs of x, scaled.
  std::vector<double> scaled(int k, const FlowInputs& x) const;

  FlowTimeSamples samples_;
  std::array<OutputScaling, kFlowOutputs> scaling_;  ///< per output, as the GP's
  std::array<std::shared_ptr<const Output>, kFlowOutputs> out_;
  std::array<std::vector<std::size_t>, kFlowOutputs> rows_;
  std::array<OutputFit, kFlowOutputs> fits_;
};

}  // namespace sccmix::core

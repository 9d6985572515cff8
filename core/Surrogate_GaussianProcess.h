#pragma once
// Gaussian-process regression of the flow times (Rasmussen & Williams 2006, ch. 2 and 5),
// one process per output:
//   inputs   u = (ln eta, ln rho, tau_y), each varying one scaled to [0, 1] over the rows
//            (z = (u - min) / (max - min)); inputs that do not vary are dropped;
//   output   y = ln t (times are positive and spread over a factor; the model is
//            multiplicative in them);
//   model    y(z) = h(z)^T beta + f(z) + eps,  h = (1) (constant mean, the default) or
//            (1, z) (linear mean),
//            f ~ GP(0, s2 k(z, z')), eps ~ N(0, s2 g);
//   kernel   Matern 5/2 with one length scale l_d per input:
//            k = (1 + sqrt5 r + 5 r^2 / 3) exp(-sqrt5 r),  r^2 = sum_d (z_d - z'_d)^2 / l_d^2;
//   fit      beta by generalised least squares and s2 in closed form for given (l, g); (ln l,
//            ln g) maximise the profile log marginal likelihood
//            L = -n/2 ln s2 - 1/2 ln|A| - n/2 (1 + ln 2 pi),  A = K + g I,
//            by NLopt's BOBYQA (derivative-free; Powell 2009) from several starts (the first a
//            fixed default, the others drawn from a seeded generator);
//   predict  mean and variance of universal kriging (mean coefficients' uncertainty included)
//            of a new run (noise included); t = exp(mean) (the log-normal's median) and its
//            standard deviation exp(mean + v/2) sqrt(exp(v) - 1);
//   LOO      closed form (Dubrule 1983): y_i - mu_-i = [Q y]_i / Q_ii,
//            Q = A^-1 - A^-1 H (H^T A^-1 H)^-1 H^T A^-1, at the fitted hyperparameters.
// docs/tables.md has the equations with every default and its reason.
#include <array>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "FlowTimeSurrogate.h"

namespace sccmix::core {

class Surrogate_GaussianProcess : public FlowTimeSurrogate {
 public:
  /// Of one output: ln of the length scale of each varying input (scaled units, in the order
  /// of ranges().varying()) and ln of the noise-to-signal variance ratio g.
  struct Hyperparameters {
    std::vector<double> log_length_scales;
    double log_noise_ratio = 0;
  };

  /// Fits every output that has at least 3 rows.
  explicit Surrogate_GaussianProcess(const FlowTimeSamples& samples,
                                     const SurrogateOptions& options = {});
  /// The same model at given hyperparameters (an output without any is not fitted).
  Surrogate_GaussianProcess(const FlowTimeSamples& samples,
                            const std::array<std::optional<Hyperparameters>, kFlowOutputs>& fixed,
                            const SurrogateOptions& options = {});

  std::string model() const override { return "gp"; }
  FlowTimePrediction predict(double plastic_viscosity_pa_s, double density_kg_m3,
                             double yield_stress_pa) const override;
  const std::array<OutputFit, kFlowOutputs>& fits() const override { return fits_; }

  /// Mean and standard deviation of ln t of output k at q (a new run: noise included).
  std::optional<std::pair<double, double>> predictLog(int k, const FlowInputs& q) const;
  std::optional<Hyperparameters> hyperparameters(int k) const;
  /// Leave-one-out predictions of output k in s, each by refitting beta and s2 without the
  /// row at the same hyperparameters and scaling: the check of the closed form.
  std::vector<double> leaveOneOutByRefit(int k) const;

  struct Output;  ///< one output's fitted process (Eigen types; defined in the .cpp)

 private:
  void setUp(const FlowTimeSamples& samples);
  void finish(int k, std::shared_ptr<const Output> out);
  FlowTimeSamples samples_;
  /// Per output: the inputs that vary over its rows, scaled to their [0, 1]
  std::array<OutputScaling, kFlowOutputs> scaling_;
  std::array<std::shared_ptr<const Output>, kFlowOutputs> out_;
  std::array<std::vector<std::size_t>, kFlowOutputs> rows_;
  std::array<OutputFit, kFlowOutputs> fits_;
  SurrogateOptions options_;
};

}  // namespace sccmix::core

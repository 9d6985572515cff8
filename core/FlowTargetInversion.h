#pragma once
// The plastic viscosity that reaches a flow target (a slump-flow t500, an L-box t400, a
// level-off time, alone or together) at a given density and yield stress: the surrogate
// (FlowTimeSurrogate.h) inverted over its sampled viscosity range.
//   One target:    the root of t(eta) = T by bisection (the times grow with the viscosity).
//   Several:       the minimum of chi2(eta) = sum_k ((t_k(eta) - T_k) / s_k(eta))^2, s_k the
//                  prediction's sd (without one: s_k = T_k, i.e. relative errors), on a grid of
//                  kGrid points refined by golden-section search.
//   Uncertainty:   the viscosities where chi2 <= chi2_min + 1 (for one target: where T lies
//                  within one sd of the prediction), within the sampled range; unknown when
//                  the model states no sd.
#include <optional>
#include <string>
#include <vector>

#include "FlowTimeSurrogate.h"

namespace sccmix::core {

struct FlowTarget {
  std::optional<double> t500_s, t400_s, level_off_s;
  bool empty() const { return !t500_s && !t400_s && !level_off_s; }
};

struct FlowTargetViscosity {
  double plastic_viscosity_pa_s = 0;
  std::optional<double> low_pa_s, high_pa_s;  ///< the one-sigma range; empty: unknown
  bool range_clipped = false;    ///< a bound of the range is the end of the sampled viscosities
  double chi2 = 0;               ///< at the viscosity (0 for one target reached exactly)
  FlowTimePrediction predicted;  ///< at the viscosity
};

/// Throws InputError (field "target_<output>") when a target lies outside what the sampled
/// viscosities reach, or when the surrogate has no such output.
FlowTargetViscosity viscosityForFlowTarget(const FlowTimeSurrogate& surrogate,
                                           const FlowTarget& target, double density_kg_m3,
                                           double yield_stress_pa);

}  // namespace sccmix::core

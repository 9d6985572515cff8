// Papanastasiou-regularised Bingham fluid [5.1, 5.12].
//
// References:
//   Papanastasiou T.C. (1987) Flows of materials with yield. J. Rheol. 31(5), 385-404.
#pragma once

#include <algorithm>
#include <cmath>

namespace sccmix::sim {

/// tau = eta gdot + tau_y (1 - exp(-m gdot))                                   [5.1]
/// eta_eff(gdot) = eta + tau_y (1 - exp(-m gdot)) / gdot                          [5.12]
/// gdot = sqrt(2 D:D), D = (grad v + grad v^T) / 2                            [5.13-5.15]
/// (the shear rate of simple shear; it equals sqrt(0.5 tr(d^2)) with d = grad v + grad v^T).
/// eta_eff -> eta + m tau_y as gdot -> 0. The viscosity solve is implicit, so the limit
/// is stable; eta_max_pa_s (a documented cap, see docs/sph.md) bounds the condition
/// number of the implicit solve; the tests show results converged in it.
class Rheology_Papanastasiou1987 {
 public:
  Rheology_Papanastasiou1987(double plastic_viscosity_pa_s, double yield_stress_pa, double m_s,
                             double eta_max_pa_s)
      : eta_(plastic_viscosity_pa_s), tauY_(yield_stress_pa), m_(m_s), etaMax_(eta_max_pa_s) {}

  /// Below this m gdot the series of (1 - exp(-x)) / x replaces the quotient (which loses
  /// its digits as x -> 0).
  static constexpr double kSeriesBelow = 1e-6;

  double effectiveViscosity(double gdot_per_s) const {
    double e;
    const double mg = m_ * gdot_per_s;
    if (mg < kSeriesBelow) {
      e = eta_ + tauY_ * m_ * (1.0 - 0.5 * mg);  // series of (1-exp(-x))/x
    } else {
      e = eta_ + tauY_ * (-std::expm1(-mg)) / gdot_per_s;
    }
    return std::min(e, std::max(etaMax_, eta_));
  }

  double plasticViscosity() const { return eta_; }
  double yieldStress() const { return tauY_; }

 private:
  double eta_, tauY_, m_, etaMax_;
};

}  // namespace sccmix::sim

// Final spread of a yield-stress fluid on a no-slip plate in the thin-layer regime.
//
// References:
//   Roussel N., Coussot P. (2005) "Fifty-cent rheometer" for yield stress measurements:
//   from slump to spreading flow. J. Rheol. 49(3), 705-718.
#pragma once

#include <cmath>

namespace sccmix::sim {

/// R = (225 rho g Omega^2 / (128 pi^2 tau_y))^(1/5)  (Roussel & Coussot 2005). Returns the
/// radius in m.
inline double rousselCoussotRadius_m(double density_kg_m3, double volume_m3, double yield_stress_pa,
                                     double g_m_s2 = 9.81) {
  return std::pow(225.0 * density_kg_m3 * g_m_s2 * volume_m3 * volume_m3 /
                      (128.0 * M_PI * M_PI * yield_stress_pa),
                  0.2);
}

/// Inverse: tau_y = 225 rho g Omega^2 / (128 pi^2 R^5).
inline double rousselCoussotYieldStress_pa(double density_kg_m3, double volume_m3, double radius_m,
                                           double g_m_s2 = 9.81) {
  return 225.0 * density_kg_m3 * g_m_s2 * volume_m3 * volume_m3 /
         (128.0 * M_PI * M_PI * std::pow(radius_m, 5.0));
}

}  // namespace sccmix::sim

#include "Viscosity_GhanbariKarihaloo2009.h"

#include <algorithm>
#include <cmath>

#include "Errors.h"

namespace sccmix::core {

double Viscosity_GhanbariKarihaloo2009::factor(double phi, const std::string& field) const {
  if (!(phi >= 0 && phi < 1))
    throw InputError(field, formatNumber(phi), "solid volume fraction must be in [0, 1)");
  if (phi < p_.einstein_limit) return 1.0 + p_.intrinsic_viscosity * phi;  // [4.3]
  if (phi >= p_.max_packing)
    throw InputError(field, formatNumber(phi),
                     "at or above the maximum packing phi_max = " + formatNumber(p_.max_packing) +
                         ": no finite viscosity");
  return std::pow(1.0 - phi / p_.max_packing,
                  -p_.intrinsic_viscosity * p_.max_packing);  // [4.4]
}

const char* Viscosity_GhanbariKarihaloo2009::modelName(double phi) const {
  return phi < p_.einstein_limit ? "einstein" : "krieger_dougherty";
}

double Viscosity_GhanbariKarihaloo2009::lnFactor(double phi, SuspensionLaw law) const {
  const double ie = p_.intrinsic_viscosity, pm = p_.max_packing;
  if (law == SuspensionLaw::Einstein) return std::log1p(ie * std::max(phi, 0.0));  // ln [4.3]
  const double pc = kLnFactorLinearFrom * pm;
  if (phi < pc) return -ie * pm * std::log1p(-phi / pm);  // ln [4.4]
  // C1 continuation: value and slope of ln [4.4] at pc.
  const double l0 = -ie * pm * std::log1p(-pc / pm), d0 = ie / (1.0 - pc / pm);
  return l0 + d0 * (phi - pc);
}

double Viscosity_GhanbariKarihaloo2009::fibreFactor(double vf, double ld) {
  const double pi = 3.14159265358979323846;
  return (1.0 - vf) + pi * vf * ld * ld / (3.0 * std::log(2.0 * ld));  // [4.5]
}

std::vector<ViscosityStep> Viscosity_GhanbariKarihaloo2009::stepwise(
    double paste_volume_m3, double paste_viscosity_pa_s,
    const std::vector<PhaseVolume>& phases) const {
  std::vector<ViscosityStep> steps;
  steps.reserve(phases.size());
  double v0 = paste_volume_m3;
  double eta = paste_viscosity_pa_s;
  for (const auto& ph : phases) {
    const double phi = ph.volume_m3 / (ph.volume_m3 + v0);  // [4.2]
    const double f = factor(phi, "phi of " + ph.phase);
    eta *= f;  // [4.1]
    steps.push_back({ph.phase, ph.volume_m3, phi, f, modelName(phi), eta});
    v0 += ph.volume_m3;
  }
  return steps;
}

}  // namespace sccmix::core

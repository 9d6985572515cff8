#include "PasteViscosity.h"

#include <cmath>

#include "Errors.h"

namespace sccmix::core {

double PasteComposition::cementFraction() const {
  const double vc = cement_kg_m3 / cement_density_kg_m3;
  const double vl = water_kg_m3 / water_density_kg_m3 +
                    superplasticiser_kg_m3 / superplasticiser_density_kg_m3 +
                    vma_kg_m3 / vma_density_kg_m3;
  return vc / (vc + vl);
}

double PasteComposition::superplasticiserToWater() const {
  return water_kg_m3 > 0 ? superplasticiser_kg_m3 / water_kg_m3 : 0.0;
}

PasteEstimate PasteViscosity_KriegerDoughertySP::estimate(const PasteComposition& paste) const {
  PasteEstimate e;
  const double phi = paste.cementFraction();
  const double s = paste.superplasticiserToWater();
  if (!(phi >= p_.min_cement_fraction && phi <= p_.max_cement_fraction)) {
    e.reason = "cement volume fraction of the paste " + formatNumber(phi) +
               " is outside the model's fitted range [" + formatNumber(p_.min_cement_fraction) +
               ", " + formatNumber(p_.max_cement_fraction) + "]";
    return e;
  }
  if (!(s >= 0 && s <= p_.max_sp_to_water)) {
    e.reason = "SP/water " + formatNumber(s) + " is outside the model's fitted range [0, " +
               formatNumber(p_.max_sp_to_water) + "]";
    return e;
  }
  auto kd = [&](double x) {
    return std::pow(1.0 - x / p_.max_packing, -p_.intrinsic_viscosity * p_.max_packing);
  };
  e.applies = true;
  e.viscosity_pa_s = p_.reference_viscosity_pa_s * kd(phi) / kd(p_.reference_cement_fraction) *
                     std::exp(-p_.sp_coefficient * (s - p_.reference_sp_to_water));
  return e;
}

std::unique_ptr<PasteViscosityModel> makePasteViscosityModel(const std::string& name,
                                                             const PasteModelParameters& p) {
  if (name == "krieger_dougherty_sp") return std::make_unique<PasteViscosity_KriegerDoughertySP>(p);
  if (name == "none") return nullptr;
  std::string known;
  for (const auto& n : pasteViscosityModelNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("paste_model", "\"" + name + "\"", "unknown paste model; known: " + known);
}

std::vector<std::string> pasteViscosityModelNames() {
  return {"krieger_dougherty_sp", "none"};
}

}  // namespace sccmix::core

#include "Strength_Bolomey1935.h"

namespace sccmix::core {

namespace {
/// Density of water for the air's water equivalent, kg/m3.
constexpr double kWaterDensityKgM3 = 1000.0;
}  // namespace

std::vector<StrengthParameter> Strength_Bolomey1935::defaultParameters() const {
  return {
      {"A_mpa", 25, true, 1, 200, "MPa", "fitted"},
      {"B", 0.5, false, -2, 3, "-", "Bolomey (1935): 0.5"},
      {"k_micro_silica", 1, true, 0, 5, "-", "fitted (by mass)"},
      {"k_ggbs", 0.5, true, 0, 5, "-", "fitted (by mass)"},
      {"k_fly_ash", 0.4, false, 0, 5, "-",
       "EN 206 k-value 0.4 by mass for fly ash with CEM I 42.5; no reference mix holds fly ash"},
  };
}

double Strength_Bolomey1935::cubeStrengthMpa(const StrengthComposition& c,
                                             const std::vector<double>& p,
                                             std::vector<double>* grad) const {
  static const std::vector<StrengthParameter> names = defaultParameters();
  double ceff = c.cement_kg_m3;
  for (const auto& a : c.additions)
    if (auto i = efficiencyIndex(names, a.material)) ceff += p[*i] * a.mass_kg_m3;
  const double w = c.water_kg_m3 + kWaterDensityKgM3 * c.air_volume_m3;
  const double ratio = w > 0 ? ceff / w : 0.0;
  const double f = p[0] * (ratio - p[1]);
  if (grad) {
    grad->assign(p.size(), 0.0);
    (*grad)[0] = ratio - p[1];
    (*grad)[1] = -p[0];
    for (const auto& a : c.additions)
      if (auto i = efficiencyIndex(names, a.material))
        (*grad)[*i] += w > 0 ? p[0] * a.mass_kg_m3 / w : 0.0;
  }
  return f;
}

}  // namespace sccmix::core

#include "Strength_Feret1892.h"

namespace sccmix::core {

std::vector<StrengthParameter> Strength_Feret1892::defaultParameters() const {
  // The fitted values live in data/strength_model.json; these are the start
  // and the bounds. k >= 0: an addition does not weaken the binder.
  return {
      {"K_mpa", 250, true, 1, 2000, "MPa", "fitted"},
      {"k_micro_silica", 1, true, 0, 5, "-", "fitted (by volume)"},
      {"k_ggbs", 0.5, true, 0, 5, "-", "fitted (by volume)"},
      {"k_fly_ash", 0.31, false, 0, 5, "-",
       "EN 206 k-value 0.4 by mass for fly ash with CEM I 42.5, as a factor by volume "
       "0.4 x 2300/2950; no reference mix holds fly ash"},
  };
}

double Strength_Feret1892::cubeStrengthMpa(const StrengthComposition& c,
                                           const std::vector<double>& p,
                                           std::vector<double>* grad) const {
  static const std::vector<StrengthParameter> names = defaultParameters();
  double vce = c.cement_volume_m3;
  for (const auto& a : c.additions)
    if (auto i = efficiencyIndex(names, a.material)) vce += p[*i] * a.volume_m3;
  const double rest = c.water_volume_m3 + c.air_volume_m3;
  const double total = vce + rest;
  const double r = total > 0 ? vce / total : 0.0;
  const double f = p[0] * r * r;
  if (grad) {
    grad->assign(p.size(), 0.0);
    (*grad)[0] = r * r;
    const double dfdv = total > 0 ? p[0] * 2 * r * rest / (total * total) : 0.0;
    for (const auto& a : c.additions)
      if (auto i = efficiencyIndex(names, a.material)) (*grad)[*i] += dfdv * a.volume_m3;
  }
  return f;
}

}  // namespace sccmix::core

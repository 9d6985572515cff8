#pragma once
// Feret's law (Feret 1892) with efficiency factors for the supplementary
// binders (de Larrard, Concrete Mixture Proportioning, 1999, for the
// efficiency-factor form):
//
//   f_c = K (v_ce / (v_ce + v_w + v_a))^2,   v_ce = v_c + sum_i k_i v_i
//
// v_c, v_w, v_a: volumes of cement, water and entrapped air per m3; v_i the
// volume of addition i (micro-silica, GGBS, fly ash) and k_i its efficiency
// factor BY VOLUME (an EN 206 k-value by mass k_m is k_m rho_i / rho_c here).
// K (MPa) carries the cement's strength and the aggregate's effect.
// Parameters: K_mpa, k_micro_silica, k_ggbs, k_fly_ash.
#include "Strength.h"

namespace sccmix::core {

class Strength_Feret1892 final : public StrengthModel {
 public:
  std::string id() const override { return "feret1892"; }
  std::string title() const override { return "Feret (1892) with efficiency factors"; }
  std::string equation() const override {
    return "f_c = K (v_ce / (v_ce + v_w + v_a))^2, v_ce = v_c + sum k_i v_i (volumes per m3)";
  }
  std::vector<StrengthParameter> defaultParameters() const override;
  double cubeStrengthMpa(const StrengthComposition& c, const std::vector<double>& p,
                         std::vector<double>* grad = nullptr) const override;
};

}  // namespace sccmix::core

#pragma once
// Bolomey's law (Bolomey 1935) with efficiency factors for the supplementary
// binders (the k-value concept of EN 206, 5.2.5.2; de Larrard 1999):
//
//   f_c = A (C_eff / (W + rho_w V_a) - B),   C_eff = C + sum_i k_i m_i
//
// C, W: masses of cement and water per m3 (kg); V_a the entrapped air (m3,
// counted as water of the same volume); m_i the mass of addition i and k_i its
// efficiency factor BY MASS (EN 206's k-value). A (MPa) carries the cement's
// strength; B is Bolomey's 0.5 unless freed.
// Parameters: A_mpa, B, k_micro_silica, k_ggbs, k_fly_ash.
#include "Strength.h"

namespace sccmix::core {

class Strength_Bolomey1935 final : public StrengthModel {
 public:
  std::string id() const override { return "bolomey1935"; }
  std::string title() const override { return "Bolomey (1935) with efficiency factors"; }
  std::string equation() const override {
    return "f_c = A (C_eff / (W + rho_w V_a) - B), C_eff = C + sum k_i m_i (masses per m3)";
  }
  std::vector<StrengthParameter> defaultParameters() const override;
  double cubeStrengthMpa(const StrengthComposition& c, const std::vector<double>& p,
                         std::vector<double>* grad = nullptr) const override;
};

}  // namespace sccmix::core

// Explicit viscous predictor (sub-cycled), the Morris et al. (1997) Laplacian.
//
// References:
//   Morris J.P., Fox P.J., Zhu Y. (1997) J. Comput. Phys. 136, 214-226.
#pragma once

#include <vector>

#include "sim/ViscositySolver.h"

namespace sccmix::sim {

/// Forward-Euler form of Viscosity_ImplicitMorris1997 (same operator, walls and friction),
/// sub-cycled so that each sub-step satisfies dt_sub <= 0.5 rho / max_a sum_b k_ab
/// (Gershgorin bound of the explicit diffusion operator). Only usable with a cap on
/// eta_eff (eta_max_pa_s), because the sub-step count grows with eta_eff; iterations()
/// reports the number of sub-steps.
class Viscosity_ExplicitMorris1997 : public ViscositySolver {
 public:
  std::string name() const override { return "explicit"; }
  void predict(const StepData& d, const std::vector<double>& eta, const std::vector<Vec3>& vIn,
               std::vector<Vec3>& vOut) override;

 private:
  std::vector<Vec3> v_, acc_;
};

}  // namespace sccmix::sim

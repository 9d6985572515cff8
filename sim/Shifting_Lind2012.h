// Particle shifting against clustering and voids.
//
// References:
//   Xu R., Stansby P., Laurence D. (2009) Accuracy and stability in incompressible SPH
//   (ISPH) based on the projection method and a new approach. J. Comput. Phys. 228,
//   6703-6725.
//   Lind S.J., Xu R., Stansby P.K., Rogers B.D. (2012) Incompressible smoothed particle
//   hydrodynamics for free-surface flows: a generalised diffusion-based algorithm for
//   stability and validations for impulsive flows and propagating waves. J. Comput. Phys.
//   231, 1499-1523.
//   Skillen A., Lind S., Stansby P.K., Rogers B.D. (2013) Comput. Methods Appl. Mech.
//   Engrg. 265, 163-173 (velocity-scaled diffusion coefficient).
#pragma once

#include <string>
#include <vector>

#include "sim/ShiftingMethod.h"

namespace sccmix::sim {

/// Fickian shifting (Lind et al. 2012):  dr_a = -D grad C_a,  grad C_a = sum_b V_b grad_a W_ab
/// over fluid and wall neighbours, D = A h |v_a| dt (Skillen et al. 2013),
/// |dr| <= max_fraction r0; on the free surface only the tangential part is kept
/// (normal n = -grad C / |grad C|).
/// grad C_a is read from StepData::corrAll.gradSum (the Bonet-Lok pass sums it).
class Shifting_Lind2012 : public ShiftingMethod {
 public:
  Shifting_Lind2012(double coefficient, double maxFraction)
      : A_(coefficient), maxFrac_(maxFraction) {}
  std::string name() const override { return "lind2012"; }
  void compute(const StepData& d, double h_m, const std::vector<Vec3>& v,
               std::vector<Vec3>& dr) const override;

 private:
  double A_, maxFrac_;
};

}  // namespace sccmix::sim

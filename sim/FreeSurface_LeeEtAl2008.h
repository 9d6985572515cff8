// Free-surface detection from the kernel sum.
//
// References:
//   Lee E.-S. et al. (2008) J. Comput. Phys. 227, 8417-8436 (free surface from the
//   divergence of position / particle number density).
//   Marrone S., Colagrossi A., Le Touze D., Graziani G. (2010) Fast free-surface detection
//   and level-set function definition in SPH solvers. J. Comput. Phys. 229, 3652-3663.
#pragma once

#include "sim/StepData.h"

namespace sccmix::sim {

/// A particle is on the free surface (Dirichlet P = 0 in [5.29]) when its kernel sum
/// over fluid and wall neighbours,  S_a = sum_b V_b W_ab  (self included),  falls below
/// threshold * S_ref, where S_ref is the kernel sum of a full lattice neighbourhood.
class FreeSurface_LeeEtAl2008 {
 public:
  explicit FreeSurface_LeeEtAl2008(double threshold) : threshold_(threshold) {}
  void detect(StepData& d) const {
    d.surface.assign(static_cast<std::size_t>(d.nF), 0);
    for (int a = 0; a < d.nF; ++a) {
      d.surface[static_cast<std::size_t>(a)] =
          d.corrAll.S[static_cast<std::size_t>(a)] < threshold_ * d.kernelSumRef ? 1 : 0;
    }
  }

 private:
  double threshold_;
};

}  // namespace sccmix::sim

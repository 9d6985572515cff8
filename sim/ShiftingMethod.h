// Interface of the particle shifting of the position update [5.30]: a displacement dr_a per
// fluid particle added to x_a + dt v_a (Methods.h: makeShifting picks one by name).
#pragma once

#include <string>
#include <vector>

#include "sim/StepData.h"

namespace sccmix::sim {

class ShiftingMethod {
 public:
  virtual ~ShiftingMethod() = default;
  virtual std::string name() const = 0;
  /// dr: the shift of each fluid particle in this step (resized to d.nF); h_m: smoothing
  /// length; v: the fluid velocities after the corrector.
  virtual void compute(const StepData& d, double h_m, const std::vector<Vec3>& v,
                       std::vector<Vec3>& dr) const = 0;
};

}  // namespace sccmix::sim

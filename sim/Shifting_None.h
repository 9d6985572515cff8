// No particle shifting: the particles move with their velocity alone.
#pragma once

#include <string>
#include <vector>

#include "sim/ShiftingMethod.h"

namespace sccmix::sim {

class Shifting_None : public ShiftingMethod {
 public:
  std::string name() const override { return "none"; }
  void compute(const StepData& d, double /*h_m*/, const std::vector<Vec3>& /*v*/,
               std::vector<Vec3>& dr) const override {
    dr.assign(static_cast<std::size_t>(d.nF), Vec3::Zero());
  }
};

}  // namespace sccmix::sim

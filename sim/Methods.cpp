#include "sim/Methods.h"

#include <stdexcept>

#include "sim/Shifting_Lind2012.h"
#include "sim/Shifting_None.h"
#include "sim/Viscosity_ExplicitMorris1997.h"
#include "sim/Viscosity_ImplicitMorris1997.h"

namespace sccmix::sim {

std::unique_ptr<ViscositySolver> makeViscositySolver(const std::string& name) {
  if (name == "implicit") return std::make_unique<Viscosity_ImplicitMorris1997>();
  if (name == "explicit") return std::make_unique<Viscosity_ExplicitMorris1997>();
  throw std::invalid_argument("unknown viscosity method '" + name + "' (implicit, explicit)");
}

std::unique_ptr<ShiftingMethod> makeShifting(const std::string& name, double coefficient,
                                             double maxFraction) {
  if (name == "lind2012") return std::make_unique<Shifting_Lind2012>(coefficient, maxFraction);
  if (name == "none") return std::make_unique<Shifting_None>();
  throw std::invalid_argument("unknown shifting method '" + name + "' (lind2012, none)");
}

std::vector<std::string> viscosityMethods() {
  return {"implicit", "explicit"};
}
std::vector<std::string> shiftingMethods() {
  return {"lind2012", "none"};
}
std::vector<std::string> generationMethods() {
  return {"random", "lattice"};
}

}  // namespace sccmix::sim

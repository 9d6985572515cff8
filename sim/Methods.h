// Registry: the physics methods that have alternatives, picked by name.
//
//   viscosity: "implicit" -> Viscosity_ImplicitMorris1997 (default; stable at the full
//                             Papanastasiou limit)
//              "explicit" -> Viscosity_ExplicitMorris1997 (sub-cycled; needs eta_max cap)
//   shifting:  "lind2012" -> Shifting_Lind2012, "none"
//   generation (scenes): "random" (seeded random sequential addition, as in the thesis),
//                        "lattice" (simple cubic lattice)
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/ViscositySolver.h"

namespace sccmix::sim {

std::unique_ptr<ViscositySolver> makeViscositySolver(const std::string& name);
std::vector<std::string> viscosityMethods();
std::vector<std::string> shiftingMethods();
std::vector<std::string> generationMethods();

}  // namespace sccmix::sim

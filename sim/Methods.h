// Registry: the physics methods that have alternatives, picked by name.
//
//   viscosity: "implicit" -> Viscosity_ImplicitMorris1997 (default; stable at the full
//                             Papanastasiou limit)
//              "explicit" -> Viscosity_ExplicitMorris1997 (sub-cycled; needs eta_max cap)
//   shifting:  "lind2012" -> Shifting_Lind2012 (default), "none" -> Shifting_None
//   generation (scenes): "random" (seeded random sequential addition, as in the thesis),
//                        "lattice" (simple cubic lattice)
// An unknown name throws std::invalid_argument.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/ShiftingMethod.h"
#include "sim/ViscositySolver.h"

namespace sccmix::sim {

std::unique_ptr<ViscositySolver> makeViscositySolver(const std::string& name);
/// coefficient: A of D = A h |v| dt; maxFraction: |dr| <= maxFraction r0 per step
/// (SolverParams::shifting_coefficient, shifting_max_fraction; unused by "none").
std::unique_ptr<ShiftingMethod> makeShifting(const std::string& name, double coefficient,
                                             double maxFraction);
std::vector<std::string> viscosityMethods();
std::vector<std::string> shiftingMethods();
std::vector<std::string> generationMethods();

}  // namespace sccmix::sim

#pragma once
// Strength grades for the design search (the thesis's mixes by grade):
// what a mix of a grade must hold (binder, water/binder, SP/water,
// paste/solids, target viscosity) and where it may roam (bounds per
// constituent). Data: data/grades.json, read by the app into these structs.
//
// JSON format of data/grades.json:
//   {
//    "about": "...", "superplasticiser_note": "...", "bounds_note": "...",
//    "grades": [
//     {
//      "id": "60",                      // unique; findGrade matches it first
//      "aliases": ["C50/60"],           // other names accepted by findGrade
//      "cube_strength_mpa": 60,         // 28-day cube strength
//      "strength_class": "C50/60",      // optional: EN 206 class with this cube strength
//      "fibres_volume_fraction": 0.005, // optional, default 0
//      "fibre_length_mm": 30,           // optional, default 30 (thesis)
//      "fibre_diameter_mm": 0.55,       // optional, default 0.55 (thesis)
//      "binder": ["cement", "ggbs"],    // materials counted as binder (cement first)
//      "water_to_binder": 0.50,         // by mass
//      "superplasticiser_to_water": 0.02,  // by mass
//      "reference_mix": "mix3",         // id of data/mixes/<id>.json
//      "paste_to_solids": 0.675,        // by volume, Table 4.4
//      "target_viscosity_pa_s": 10,     // plastic viscosity without fibres
//      "target_viscosity_with_fibres_pa_s": 43.15,  // optional, informative
//      "target_reason": "...",          // why this target
//      "solid_phases": ["ggbs", "limestone_powder", "sand", "coarse_aggregate"],
//                                       // constituent names (materials or size
//                                       // fractions such as quartz_sand_9_300um)
//      "bounds_kg_m3": {"cement": [235, 355], "ggbs": [80, 120], ...}
//                                       // [min, max] for cement and every solid phase
//     }, ...]
//   }
// Lengths in the JSON are mm (as in recipes); the struct holds metres.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "Recipe.h"

namespace sccmix::core {

struct ConstituentBounds {
  double min_kg_m3 = 0;
  double max_kg_m3 = 0;
};

struct Grade {
  std::string id;                    ///< "60", "100f"
  std::vector<std::string> aliases;  ///< "C50/60"
  double cube_strength_mpa = 0;
  std::optional<std::string> strength_class;  ///< EN 206, where one has this cube strength
  double fibres_volume_fraction = 0;
  double fibre_length_m = 0.030;
  double fibre_diameter_m = 0.00055;
  double fibre_density_kg_m3 = 7800;
  std::vector<std::string> binder;  ///< cement first, then CRMs
  double water_to_binder = 0;
  double superplasticiser_to_water = 0;
  std::string reference_mix;         ///< mix id
  double paste_to_solids = 0;        ///< by volume (Table 4.4)
  double target_viscosity_pa_s = 0;  ///< without fibres
  std::optional<double> target_viscosity_with_fibres_pa_s;
  std::string target_reason;
  std::vector<std::string> solid_phases;            ///< constituent names, finest first
  std::map<std::string, ConstituentBounds> bounds;  ///< cement and each solid phase

  /// The grade's fibres, if any.
  std::optional<Fibres> fibres() const;
  /// "cement": the first binder entry.
  const std::string& cement() const;
};

/// Checks a grade against the material library: known materials, binder
/// starting with a kind-binder material, ratios > 0, bounds min <= max for
/// cement and every solid phase, target > 0. Throws InputError naming the
/// field ("grades[60].bounds_kg_m3.sand").
void validateGrade(const Grade& grade, const MaterialLibrary& materials);

/// Cube strength of an EN 206 class name: "C50/60" -> 60; nullopt otherwise.
std::optional<double> cubeStrengthOfClass(const std::string& name);

/// Finds a grade by id ("60", "100f"), alias, EN 206 class ("C50/60": the
/// cube strength after the slash), or cube strength ("60", "60 MPa"; the grade
/// without fibres first; "100f" or "100 f" for the one with fibres).
/// Throws InputError listing the known grades when nothing matches.
const Grade& findGrade(const std::vector<Grade>& grades, const std::string& query);

}  // namespace sccmix::core

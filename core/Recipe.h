#pragma once
// A recipe: constituents in kg per m3 of concrete (recipe JSON v1, see
// docs/recipe-v1.md), optional fibres, and the rheological inputs the user
// may know (paste viscosity, yield stress).
#include <optional>
#include <string>
#include <vector>

#include "Materials.h"

namespace sccmix::core {

struct Constituent {
  std::string name;      ///< as written in the recipe, e.g. "quartz_sand_9_300um"
  std::string material;  ///< library material it resolves to, e.g. "quartz_sand"
  MaterialKind kind = MaterialKind::Filler;
  std::string phase;  ///< solid phase in the viscosity model (empty for liquids)
  int phase_order = 0;
  double mass_kg_m3 = 0;
  double density_kg_m3 = 0;
  double volumeM3() const { return mass_kg_m3 / density_kg_m3; }
};

/// Steel fibres as slender rigid rods [4.5].
struct Fibres {
  double volume_fraction = 0;  ///< of the concrete volume
  double length_m = 0;
  double diameter_m = 0;
  double density_kg_m3 = 7800;
  double aspectRatio() const { return length_m / diameter_m; }
  double massKgPerM3() const { return volume_fraction * density_kg_m3; }
};

struct Recipe {
  std::string id;
  std::string name;
  std::vector<Constituent> constituents;
  std::optional<Fibres> fibres;
  std::optional<double> paste_viscosity_pa_s;
  std::optional<double> yield_stress_pa;
  double air_content = 0;  ///< entrapped air, volume fraction of 1 m3
  std::optional<double> cube_strength_mpa;
  /// Order in which the viscosity model adds the solid phases (finest first);
  /// empty: the materials' phase_order. A proportioned recipe carries the
  /// order it was designed with, so that its viscosity reproduces.
  std::vector<std::string> viscosity_order;

  /// Total mass of the constituents of one kind (kg/m3).
  double massOfKind(MaterialKind kind) const;
  /// Mass of the constituents resolving to one material (kg/m3).
  double massOfMaterial(const std::string& material) const;
  /// Index of the constituent with this exact name, or -1.
  int indexOf(const std::string& constituent) const;
};

/// Tolerances on the volume balance of a recipe (the thesis's own
/// tables lie within 0.981-1.010 m3).
struct VolumeTolerance {
  double warn_fraction = 0.01;   ///< |V - 1 m3| above this: a warning
  double error_fraction = 0.05;  ///< above this: an input error
};

/// Bounds beyond which an input describes no concrete: it is refused as bad
/// input instead of being computed with (a viscosity of 1e71 Pa s, a
/// simulation that never ends).
struct PhysicalLimits {
  /// Paste viscosity: two orders above the thesis's SCC pastes (0.1-2 Pa s).
  static constexpr double max_paste_viscosity_pa_s = 100;
  /// Density of any material: osmium's, the densest element.
  static constexpr double max_density_kg_m3 = 22600;
  /// Fibre length/diameter: steel fibres for concrete (EN 14889-1) lie
  /// within 20-100; beyond 200 the slender-rod law [4.5] is not for concrete.
  static constexpr double max_fibre_aspect_ratio = 200;
  /// Yield stress of a fresh concrete: above the Abrams cone's hydrostatic stress
  /// rho g H (about 7 kPa at 2400 kg/m3, 300 mm) nothing flows out of the cone.
  static constexpr double max_yield_stress_pa = 1e4;
};

struct ConstituentVolume {
  std::string name;
  double mass_kg_m3;
  double volume_m3;
};

/// The basic figures of a recipe: volumes, masses and ratios.
struct RecipeSummary {
  std::vector<ConstituentVolume> volumes;  ///< every constituent, then fibres, then air
  double total_volume_m3 = 0;              ///< constituents + fibres + air
  double total_mass_kg = 0;                ///< per nominal m3
  double binder_kg_m3 = 0;                 ///< cement + CRMs
  double cement_kg_m3 = 0;
  double water_kg_m3 = 0;
  double superplasticiser_kg_m3 = 0;
  double water_to_binder = 0;
  double water_to_cement = 0;
  double superplasticiser_to_water = 0;
  double paste_volume_m3 = 0;      ///< cement, CRMs, filler, water, admixtures
  double solids_volume_m3 = 0;     ///< fine and coarse aggregate
  double paste_to_solids = 0;      ///< by volume (Table 4.4)
  double fresh_density_kg_m3 = 0;  ///< total mass / total volume
  std::vector<std::string> warnings;
};

/// Checks amounts, fibres and the volume balance; throws InputError on the
/// first hard error and returns the warnings.
std::vector<std::string> validateRecipe(const Recipe& recipe, const VolumeTolerance& tol = {});

/// Volumes and ratios of a recipe (validates it first).
RecipeSummary computeRecipeSummary(const Recipe& recipe, const VolumeTolerance& tol = {});

}  // namespace sccmix::core

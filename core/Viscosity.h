#pragma once
// core::estimateViscosity: the plastic viscosity of a recipe, step by step as
// in the thesis (Ch. 4, [4.1]-[4.5]), with the paste viscosity from the user,
// the recipe or a paste model, in that order of precedence.
#include <optional>
#include <string>
#include <vector>

#include "PasteViscosity.h"
#include "Recipe.h"
#include "Viscosity_GhanbariKarihaloo2009.h"

namespace sccmix::core {

struct ViscosityOptions {
  SuspensionParameters suspension;
  /// Phases in the order they are added (finest first); empty: the recipe's
  /// viscosity_order, else the materials' phase_order. Must name every solid
  /// phase of the recipe once.
  std::vector<std::string> order;
  std::optional<double> paste_viscosity_pa_s;        ///< overrides the recipe's
  const PasteViscosityModel* paste_model = nullptr;  ///< used when no value is given
};

struct ViscosityResult {
  double paste_viscosity_pa_s = 0;
  std::string paste_viscosity_source;  ///< "option", "recipe" or "model:<name>"
  double paste_volume_m3 = 0;          ///< cement + water + admixtures
  std::vector<ViscosityStep> steps;    ///< solid phases, then fibres if any
  double plastic_viscosity_without_fibres_pa_s = 0;
  double plastic_viscosity_pa_s = 0;
};

/// The solid phases of a recipe in the order the model adds them.
std::vector<PhaseVolume> solidPhases(const Recipe& recipe, const std::vector<std::string>& order);

/// Paste of a recipe (cement, water, SP, VMA), for the paste model.
PasteComposition pasteOf(const Recipe& recipe);

ViscosityResult estimateViscosity(const Recipe& recipe, const ViscosityOptions& options = {});

}  // namespace sccmix::core

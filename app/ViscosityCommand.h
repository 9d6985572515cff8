#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "AppContext.h"
#include "core/Recipe.h"
#include "core/Viscosity.h"

namespace sccmix::app {

struct ViscosityCommandOptions {
  std::string recipe;
  std::optional<double> paste_viscosity_pa_s;
  std::vector<std::string> order;
  double phi_max = 0.63;
  double intrinsic_viscosity = 2.5;
  bool json = false;
};

/// `sccmix viscosity RECIPE`: the stepwise micromechanical model of the thesis's Ch. 4
/// ([4.1]-[4.5]) (core::estimateViscosity), a row per step.
void setupViscosityCommand(CLI::App& parent, AppContext& ctx);
/// The model's result for a recipe with the options' paste viscosity, order, phi_m and [eta].
core::ViscosityResult recipeViscosity(const core::Recipe& recipe,
                                      const ViscosityCommandOptions& options,
                                      const AppContext& ctx);
/// `viscosity --json`: recipe, paste viscosity and source, phi_max, the steps, the results.
nlohmann::ordered_json viscosityJson(const core::Recipe& recipe, const core::ViscosityResult& r,
                                     const ViscosityCommandOptions& options);
void runViscosity(const ViscosityCommandOptions& options, const AppContext& ctx);

}  // namespace sccmix::app

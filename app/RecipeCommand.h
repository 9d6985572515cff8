#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "AppContext.h"
#include "FlowSource.h"
#include "RecipeFile.h"
#include "core/Correlation.h"
#include "core/Recipe.h"
#include "core/Strength.h"

namespace sccmix::app {

struct RecipeShowOptions {
  std::string recipe;  ///< id (mix1..mix8) or path
  bool json = false;
  FlowSourceOptions flow;  ///< --table, --model (FlowSource.h)
};

/// `sccmix recipe show RECIPE [--json] [--table NAME[,NAME...]] [--model M]`: volumes and ratios
/// (core::computeRecipeSummary), the predicted strength (core::predictStrength; JSON key
/// `strength`) where data/ has a strength model, and the predicted flow times at the recipe's
/// plastic viscosity, fresh density and the engine's yield stress (FlowSource.h; JSON key
/// `predicted`, as design's).
void setupRecipeCommand(CLI::App& parent, AppContext& ctx);
void runRecipeShow(const RecipeShowOptions& options, const AppContext& ctx);
/// `recipe show --json`: recipe, source, constituents, totals, ratios, warnings, strength.
nlohmann::ordered_json recipeShowJson(const LoadedRecipe& loaded, const core::RecipeSummary& s,
                                      const std::optional<core::StrengthPrediction>& strength);
/// The flow times at the recipe's plastic viscosity (core's model with the context's paste
/// model), fresh density and the source's yield stress; none, with a warning, when the
/// recipe's viscosity cannot be estimated. Reads the project database only if it exists.
std::optional<core::FlowTimePrediction> recipeFlowTimes(const FlowSourceOptions& flow,
                                                        const core::Recipe& recipe,
                                                        const core::RecipeSummary& s,
                                                        const AppContext& ctx);

}  // namespace sccmix::app

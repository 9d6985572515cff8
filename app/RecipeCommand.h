#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "AppContext.h"
#include "RecipeFile.h"
#include "core/Recipe.h"
#include "core/Strength.h"

namespace sccmix::app {

struct RecipeShowOptions {
  std::string recipe;  ///< id (mix1..mix8) or path
  bool json = false;
};

/// `sccmix recipe show RECIPE [--json]`: volumes and ratios (core::computeRecipeSummary), and the
/// predicted strength (core::predictStrength; JSON key `strength`) where data/ has a strength
/// model.
void setupRecipeCommand(CLI::App& parent, AppContext& ctx);
void runRecipeShow(const RecipeShowOptions& options, const AppContext& ctx);
/// `recipe show --json`: recipe, source, constituents, totals, ratios, warnings, strength.
nlohmann::ordered_json recipeShowJson(const LoadedRecipe& loaded, const core::RecipeSummary& s,
                                      const std::optional<core::StrengthPrediction>& strength);

}  // namespace sccmix::app

#pragma once
// Recipe JSON v1 (docs/recipe-v1.md) <-> core::Recipe.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "AppContext.h"
#include "core/Recipe.h"

namespace sccmix::app {

/// The schema string of a recipe file; a recipe that gives another one is refused.
inline constexpr const char* kRecipeSchema = "sccmix.recipe/1";

struct LoadedRecipe {
  core::Recipe recipe;
  std::string source;                 ///< file path it came from
  std::vector<std::string> warnings;  ///< e.g. SP given twice
  nlohmann::json original;            ///< the JSON it was read from (a checkpoint keeps it)
};

/// Parses a recipe object. `source` names it in messages. Throws
/// core::InputError naming the field, value and limit.
LoadedRecipe parseRecipe(const nlohmann::json& j, const core::MaterialLibrary& materials,
                         const std::string& source);

/// Resolves `idOrPath`: a reference mix id of data/mixes ("mix4") or a file.
std::string resolveRecipePath(const std::string& idOrPath, const AppContext& ctx);

/// Reads a recipe by id or path.
LoadedRecipe loadRecipeFile(const std::string& idOrPath, const AppContext& ctx);
core::Recipe loadRecipe(const std::string& idOrPath, const AppContext& ctx);

/// Recipe JSON v1 of a recipe: kg_per_m3 (SP as a mass), fibres, rheology.
nlohmann::json recipeToJson(const core::Recipe& recipe);

/// Reference mix ids found in data/mixes.
std::vector<std::string> referenceMixIds(const AppContext& ctx);

}  // namespace sccmix::app

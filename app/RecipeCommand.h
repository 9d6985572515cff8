#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "AppContext.h"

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

}  // namespace sccmix::app

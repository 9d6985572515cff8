#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "AppContext.h"
#include "FlowSource.h"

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

}  // namespace sccmix::app

#pragma once
// `sccmix export ID|RECIPE [--format json|csv] [--batch-volume M3] [--nominal] [--out FILE]`
//
// json: the recipe JSON v1 (canonical: every constituent as a mass, densities
//       explicit) plus `provenance` {tool, exported_utc, source, method,
//       target, inputs} and `viscosity` (what sccmix computes for it); with
//       --batch-volume also `batch` (the ticket below).
// csv:  a batch ticket, header `ingredient,unit,amount`, one row per
//       constituent (kg) for --batch-volume m3 (default 1). Yield-corrected
//       by default (core/BatchTicket.h): the batch really makes that volume;
//       --nominal scales kg/m3 x volume instead.
// ID is a database id (recipe:N, design:N[:K]; DbCommand.h), RECIPE a
// reference mix id or a file. An exported recipe re-imports with the same
// viscosity.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "AppContext.h"
#include "RecipeFile.h"
#include "core/BatchTicket.h"

namespace sccmix::app {

struct ExportCommandOptions {
  std::string recipe;
  std::string format = "json";
  std::optional<double> batch_volume_m3;
  bool nominal = false;
  std::string out;
};

/// A recipe with the JSON it came from (database or file).
struct SourcedRecipe {
  LoadedRecipe loaded;
  nlohmann::json original;  ///< the stored / file JSON
  std::string source;       ///< "sccmix.db: recipe:3" or a file path
};

/// Loads ID|RECIPE: a database id (opens the project database) or a recipe
/// id/file.
SourcedRecipe loadRecipeOrDbRef(const std::string& idOrPath, const AppContext& ctx);

/// The export JSON of a recipe (schema v1 + provenance + viscosity).
nlohmann::ordered_json exportRecipeJson(const SourcedRecipe& r, const AppContext& ctx);

nlohmann::ordered_json batchTicketJson(const core::BatchTicket& t);
std::string batchTicketCsv(const core::BatchTicket& t);

void setupExportCommand(CLI::App& parent, AppContext& ctx);
void runExport(const ExportCommandOptions& options, const AppContext& ctx);

}  // namespace sccmix::app

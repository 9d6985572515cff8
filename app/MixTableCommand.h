#pragma once
// `sccmix mix-table [--grades 35,45,60,80,100] [--count 4]
//   [--format text|csv|json|markdown] [--objective closest|...]`
//
// The thesis's typical-mix tables, one per grade, by the design search:
// constituents, SP/w, w/b, w/c, viscosity without and with fibres, error %,
// predicted t500, t200, t400, level-off time (from the database's default
// correlation table, thesis_mix4 until the engine builds its own; every
// prediction names its table), EN 206 classes, and the predicted cube and
// cylinder strength with its EN 206 compressive-strength class
// (data/strength_model.json). README's main job.
// csv: one row per mix (grade, mix, constituents in kg/m3, ratios, ...).
// json: {"correlation_table", "grades": [design of each grade (as `design --json`)]}.
// A grade that is infeasible is reported and the command exits 4 at the end.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "AppContext.h"
#include "Database.h"
#include "core/DesignSearch.h"

namespace sccmix::app {

struct MixTableCommandOptions {
  std::vector<std::string> grades = {"35", "45", "60", "80", "100"};
  int count = 4;
  std::string format = "text";
  std::string objective = "closest";
};

/// One grade's design search.
struct GradeRun {
  core::DesignRequest request;
  core::DesignResult result;
};

/// The grades' design searches (each grade once) and the messages of those infeasible.
struct MixTableRun {
  std::vector<GradeRun> grades;
  std::vector<std::string> failures;
};

/// Resolves every grade first (a typo fails before any work is done), then designs each.
MixTableRun runMixTableSearch(const MixTableCommandOptions& options, const AppContext& ctx,
                              const Database& db);
/// `--format json`: {"correlation_table", "count", "grades": [...]}.
nlohmann::ordered_json mixTableJson(const MixTableRun& run, const MixTableCommandOptions& options);
/// `--format csv`: one row per mix.
std::string mixTableCsv(const std::vector<GradeRun>& runs);

void setupMixTableCommand(CLI::App& parent, AppContext& ctx);
void runMixTable(const MixTableCommandOptions& options, const AppContext& ctx);

}  // namespace sccmix::app

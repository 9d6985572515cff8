#pragma once
// `sccmix mix-table [--grades 35,45,60,80,100] [--count 4]
//   [--format text|csv|json|markdown] [--objective closest|...]
//   [--table NAME[,NAME...]] [--model auto|gp|quadratic|monotone]`
//
// The thesis's typical-mix tables, one per grade, by the design search:
// constituents, SP/w, w/b, w/c, viscosity without and with fibres, error %,
// predicted t500, t200, t400, level-off time with their sd where the source
// states one (FlowSource.h: data/tables/defaults.json, thesis_mix4 until the
// engine's tables are shipped; every prediction names its source), EN 206 classes, and the
// predicted cube and cylinder strength with its EN 206 compressive-strength class
// (data/strength_model.json). README's main job.
// csv: one row per mix (grade, mix, constituents in kg/m3, ratios, ...; the
// sds, the flow model and the extrapolated inputs last).
// json: {"correlation_table", "grades": [design of each grade (as `design --json`)]}.
// A grade that is infeasible is reported and the command exits 4 at the end.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "AppContext.h"
#include "Database.h"
#include "FlowSource.h"
#include "core/DesignSearch.h"

namespace sccmix::app {

struct MixTableCommandOptions {
  std::vector<std::string> grades = {"35", "45", "60", "80", "100"};
  int count = 4;
  std::string format = "text";
  std::string objective = "closest";
  FlowSourceOptions flow;  ///< --table, --model (FlowSource.h)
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
  const FlowSource* flow = nullptr;  ///< the flow times' source (loadFlowSource's, cached)
};

/// Resolves every grade first (a typo fails before any work is done), then designs each.
MixTableRun runMixTableSearch(const MixTableCommandOptions& options, const AppContext& ctx,
                              const Database& db);
/// `--format json`: {"correlation_table", ["flow_source",] "count", "grades": [...]}.
nlohmann::ordered_json mixTableJson(const MixTableRun& run, const MixTableCommandOptions& options);
/// `--format csv`: one row per mix.
std::string mixTableCsv(const std::vector<GradeRun>& runs);

void setupMixTableCommand(CLI::App& parent, AppContext& ctx);
void runMixTable(const MixTableCommandOptions& options, const AppContext& ctx);

}  // namespace sccmix::app

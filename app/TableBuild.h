#pragma once
// The pieces of a correlation-table build that `tables build` and the batch-scheduler commands
// `tables plan|run|merge` share: the family's scene parameters, the runs of a grid with their
// keys, one run with checkpoints, a run stored with its key, and the table assembled from the
// stored runs. A run's key is the FNV-1a hash of everything its result depends on (engine
// version, scene, material, resolution, seed, end, data/sim/defaults.json), so a run whose key
// is stored is never repeated, wherever it ran.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "AppContext.h"
#include "Database.h"
#include "TablesCommand.h"
#include "sim/scenes/LBoxScene.h"
#include "sim/scenes/SlumpFlowScene.h"

namespace sccmix::app {

/// One run of a build: a scene at one plastic viscosity.
struct TableRun {
  std::string scene;  ///< "slump" or "lbox"
  double density_kg_m3 = 0, yield_stress_pa = 0;
  double viscosity_pa_s = 0;
  nlohmann::json key_inputs;  ///< everything its result depends on
  std::string key;            ///< hash of key_inputs
};

/// The families' materials (every density with every yield stress) and the scenes'
/// parameters, as every run of the build takes them.
struct TableFamily {
  std::vector<double> densities_kg_m3, yield_stresses_pa;
  sim::SlumpFlowParams slump;
  sim::LBoxParams lbox;
  std::string defaults_text;  ///< data/sim/defaults.json as read (part of every key)
};

/// The 64-bit FNV-1a hash of text, as 16 hex digits.
std::string fnvHex(const std::string& text);

TableFamily makeTableFamily(const TablesCommandOptions& o, const AppContext& ctx);

/// The runs of the grid: tests (in --tests order) by densities by yield stresses by viscosities
/// (each increasing).
std::vector<TableRun> planTableRuns(const TablesCommandOptions& o, const TableFamily& f);

/// The stored run of this key in db, if any.
std::optional<SimulationRunRecord> storedTableRun(const Database& db, const std::string& key);

/// Runs one scene of the build with checkpoints in dir, from its checkpoint if one is there.
/// Returns the result's keys for the table (t500_s or the L-box times), or nullopt when
/// stopped by a signal (the checkpoint stays).
std::optional<nlohmann::json> runTableRun(const TableRun& r, const TableFamily& f,
                                          const std::string& dir, double every_s,
                                          const sim::ProgressCallback& progress, double& wall_s,
                                          long& steps);

/// Stores a finished run with its key and table name (and `extra` parameters); returns its id.
std::int64_t storeTableRun(Database& db, const TableRun& r, const std::string& table,
                           const nlohmann::json& result, long steps, double wall_s,
                           const nlohmann::json& extra = nlohmann::json::object());

/// The table of the finished runs: one column per scene's times, a row per density, yield
/// stress and viscosity. One family gives density_kg_m3 and yield_stress_pa as numbers,
/// several as arrays of one value per row (docs/tables.md).
nlohmann::json assembleTable(const std::string& name, const TableFamily& f,
                             const std::vector<TableRun>& runs,
                             const std::vector<nlohmann::json>& results,
                             const std::vector<std::int64_t>& ids,
                             const std::vector<double>& walls);

/// Checks the table (every run reached its mark; the checks of every table) and stores it
/// under its name, replacing one of that name. Returns its id.
std::int64_t storeTable(Database& db, const nlohmann::json& table);

}  // namespace sccmix::app

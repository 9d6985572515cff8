#pragma once
// Where the predicted flow times of mix-table, design, recipe show, proportion and report come
// from: a flow-time surrogate (core/FlowTimeSurrogate.h) fitted to one or more correlation tables.
//
//   --table NAME[,NAME...]  the tables: each a table of the project database (`tables build`,
//                           `db import`), else data/tables/NAME.json, else a file path;
//   --model auto|gp|quadratic|monotone   the surrogate ("auto": monotone for one table of one
//                           family, gp otherwise).
// Without --table: the database's default table when one was set with
// `db import FILE --kind table --default`, else data/tables/defaults.json
// ({"tables": [...], "model": ...}: the engine's shipped tables with gp; without the file,
// thesis_mix4 with the monotone model). Every mix is predicted at its own plastic viscosity, fresh
// density and the engine's yield stress (data/sim/defaults.json: the one `simulate` takes without
// --tau-y).
#include <CLI/CLI.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "AppContext.h"
#include "Database.h"
#include "core/FlowTimeSurrogate.h"

namespace sccmix::app {

struct FlowSourceOptions {
  std::vector<std::string> tables;  ///< empty: the default source
  std::string model;                ///< empty: the default source's, or "auto" with --table
};

/// Adds --table and --model to cmd.
void addFlowSourceOptions(CLI::App& cmd, FlowSourceOptions& o);

struct FlowSource {
  std::shared_ptr<const core::FlowTimeSurrogate> surrogate;
  std::vector<core::CorrelationTable> tables;
  std::string model;   ///< as resolved: gp, quadratic or monotone
  std::string origin;  ///< "--table", "database default" or the defaults file's path
  double yield_stress_pa = 0;
  std::string yield_stress_source;
  /// The tables built by another engine version than this one's (stale: the engine's results
  /// may have moved since); a warning names each when the source is loaded.
  std::vector<std::string> stale_tables;
  /// The flow times of a mix of this plastic viscosity and fresh density at the source's yield
  /// stress (as every command predicts them).
  core::FlowTimePrediction predict(double plastic_viscosity_pa_s, double density_kg_m3) const {
    return surrogate->predict(plastic_viscosity_pa_s, density_kg_m3, yield_stress_pa);
  }
};

/// One table by name (database, then data/tables/NAME.json) or path. Throws core::FileError.
core::CorrelationTable loadNamedTable(const std::string& name, const AppContext& ctx,
                                      const Database& db);

/// The source of the options: the tables read each call, the fit kept per process for the
/// same model and table contents.
const FlowSource& loadFlowSource(const FlowSourceOptions& o, const AppContext& ctx,
                                 const Database& db);

/// {name, model, tables, origin, yield_stress_pa, yield_stress_source, stale_tables}.
nlohmann::ordered_json flowSourceJson(const FlowSource& s);

/// "2.20" or "2.20 ± 0.05" (digits after the point), "-" when absent.
std::string timeWithSd(const std::optional<double>& mean, const std::optional<double>& sd,
                       int digits);

}  // namespace sccmix::app

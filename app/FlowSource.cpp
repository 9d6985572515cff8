#include "FlowSource.h"

#include <cstdio>
#include <filesystem>
#include <map>

#include "Checkpoint.h"
#include "DataFiles.h"
#include "JsonFile.h"
#include "SimDefaults.h"
#include "TextTable.h"
#include "Warnings.h"
#include "core/Errors.h"

namespace sccmix::app {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

void addFlowSourceOptions(CLI::App& cmd, FlowSourceOptions& o) {
  cmd.add_option("--table", o.tables,
                 "Correlation tables of the flow times: names in the project database or "
                 "data/tables/, or files (comma list; default: data/tables/defaults.json)")
      ->delimiter(',');
  cmd.add_option("--model", o.model,
                 "Surrogate of the flow times: auto, gp, quadratic or monotone (default: the "
                 "default source's; auto with --table)")
      ->check(CLI::IsMember({"auto", "gp", "quadratic", "monotone", "pchip"}));
}

core::CorrelationTable loadNamedTable(const std::string& name, const AppContext& ctx,
                                      const Database& db) {
  if (db.correlationTable(name)) return correlationTableFromDb(db, name);
  const fs::path data = fs::path(ctx.dataDir()) / "tables" / (name + ".json");
  if (fs::exists(data)) {
    core::CorrelationTable t = loadCorrelationTableFile(data.string());
    if (t.name.empty()) t.name = name;
    return t;
  }
  if (fs::exists(name)) {
    core::CorrelationTable t = loadCorrelationTableFile(name);
    if (t.name.empty()) t.name = fs::path(name).stem().string();
    return t;
  }
  throw core::FileError("no correlation table " + name + " in " + db.path() + ", in " +
                        (fs::path(ctx.dataDir()) / "tables").string() + " or as a file");
}

namespace {

/// data/tables/defaults.json: the default tables and model.
std::pair<std::vector<std::string>, std::string> defaultSource(const AppContext& ctx,
                                                               std::string& origin) {
  const fs::path path = fs::path(ctx.dataDir()) / "tables" / "defaults.json";
  origin = path.string();
  if (!fs::exists(path)) return {{"thesis_mix4"}, "monotone"};
  const nlohmann::json j = readJsonFile(path.string(), "default flow-time source");
  std::vector<std::string> tables;
  if (!j.is_object() || !j.contains("tables") || !j.at("tables").is_array() ||
      j.at("tables").empty())
    throw core::InputError(path.string() + ": tables",
                           j.contains("tables") ? j["tables"].dump() : "missing",
                           "an array of table names");
  for (const auto& t : j.at("tables")) {
    if (!t.is_string()) throw core::InputError(path.string() + ": tables", t.dump(), "a name");
    tables.push_back(t.get<std::string>());
  }
  const std::string model = j.value("model", std::string("auto"));
  return {tables, model};
}

/// Everything of the tables a fit depends on, as text (numbers to all their digits).
std::string tablesKey(const std::vector<core::CorrelationTable>& tables) {
  std::string key;
  char buf[32];
  auto add = [&](const std::vector<double>& v) {
    for (double d : v) {
      std::snprintf(buf, sizeof buf, "%.17g,", d);
      key += buf;
    }
    key += ";";
  };
  for (const auto& t : tables) {
    key += t.name + "|" + t.source + "|" + t.engine_version + "|";
    add({t.density_kg_m3, t.yield_stress_pa});
    for (const auto* v : {&t.plastic_viscosity_pa_s, &t.t500_s, &t.t200_s, &t.t400_s,
                          &t.level_off_s, &t.density_rows_kg_m3, &t.yield_stress_rows_pa})
      add(*v);
  }
  return key;
}

}  // namespace

const FlowSource& loadFlowSource(const FlowSourceOptions& o, const AppContext& ctx,
                                 const Database& db) {
  std::vector<std::string> names = o.tables;
  std::string model = o.model, origin = "--table";
  if (names.empty()) {
    if (const auto def = db.setting("default_correlation_table")) {
      names = {*def};
      origin = "database default";
    } else {
      auto [t, m] = defaultSource(ctx, origin);
      names = t;
      if (model.empty()) model = m;
    }
  }
  if (model.empty()) model = "auto";
  // The tables are read every time (a table may have been rebuilt since, e.g. under `sccmix
  // serve`); the fit, the costly part, is kept per model and table contents.
  std::vector<core::CorrelationTable> tables;
  for (const auto& n : names) tables.push_back(loadNamedTable(n, ctx, db));
  static std::map<std::string, std::unique_ptr<FlowSource>> cache;
  constexpr std::size_t kMaxCached = 16;
  if (cache.size() > kMaxCached) cache.clear();
  const std::string key = ctx.dataDir() + "|" + model + "|" + origin + "|" + tablesKey(tables);
  auto& slot = cache[key];
  if (slot) return *slot;
  auto s = std::make_unique<FlowSource>();
  s->tables = std::move(tables);
  s->model = core::resolveSurrogateModel(model, s->tables);
  try {
    s->surrogate = core::makeFlowTimeSurrogate(s->model, s->tables);
  } catch (const core::InputError& e) {
    if (e.field() == "model") throw core::InputError("--model", e.value(), e.limit());
    throw;
  }
  s->origin = origin;
  s->yield_stress_pa = loadSimDefaults(ctx).slump.solver.yield_stress_pa;
  s->yield_stress_source = "the engine's default (data/sim/defaults.json), as simulate takes it";
  for (const auto& t : s->tables)
    if (!t.engine_version.empty() && t.engine_version != checkpointEngineVersion()) {
      s->stale_tables.push_back(t.name);
      printWarning(ctx, "correlation table " + t.name + " was built by engine " + t.engine_version +
                            ", and this is engine " + checkpointEngineVersion() +
                            ": its flow times may differ from what this engine computes "
                            "(rebuild it: scripts/build-tables.sh, or sccmix tables build)");
    }
  slot = std::move(s);
  return *slot;
}

ordered_json flowSourceJson(const FlowSource& s) {
  ordered_json j;
  j["name"] = s.surrogate->source();
  j["model"] = s.model;
  ordered_json tables = ordered_json::array();
  for (const auto& t : s.tables) tables.push_back({{"name", t.name}, {"source", t.source}});
  j["tables"] = tables;
  j["origin"] = s.origin;
  j["yield_stress_pa"] = s.yield_stress_pa;
  j["yield_stress_source"] = s.yield_stress_source;
  j["stale_tables"] = s.stale_tables;
  return j;
}

std::string timeWithSd(const std::optional<double>& mean, const std::optional<double>& sd,
                       int digits) {
  if (!mean) return "-";
  return fixed(*mean, digits) + (sd ? " ± " + fixed(*sd, digits) : std::string());
}

}  // namespace sccmix::app

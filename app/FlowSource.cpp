#include "FlowSource.h"

#include <filesystem>
#include <map>

#include "DataFiles.h"
#include "JsonFile.h"
#include "SimDefaults.h"
#include "TextTable.h"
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
  static std::map<std::string, std::unique_ptr<FlowSource>> cache;
  std::string key = ctx.dataDir() + "|" + db.path() + "|" + model;
  for (const auto& n : names) key += "|" + n;
  auto& slot = cache[key];
  if (slot) return *slot;
  auto s = std::make_unique<FlowSource>();
  for (const auto& n : names) s->tables.push_back(loadNamedTable(n, ctx, db));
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
  return j;
}

std::string timeWithSd(const std::optional<double>& mean, const std::optional<double>& sd,
                       int digits) {
  if (!mean) return "-";
  return fixed(*mean, digits) + (sd ? " ± " + fixed(*sd, digits) : std::string());
}

}  // namespace sccmix::app

#include "TableBuild.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "Checkpoint.h"
#include "DataFiles.h"
#include "JsonFile.h"
#include "SimDefaults.h"
#include "SimulateCommon.h"
#include "core/Errors.h"
#include "core/Recipe.h"

namespace sccmix::app {

namespace fs = std::filesystem;
using nlohmann::json;

std::string fnvHex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

TableFamily makeTableFamily(const TablesCommandOptions& o, const AppContext& ctx) {
  TableFamily f;
  const SimDefaults& d = loadSimDefaults(ctx);
  f.slump = d.slump;
  f.lbox = d.lbox;
  f.lbox.bars = o.bars;
  if (!o.densities.empty())
    f.densities_kg_m3 = parseGrid(o.densities, {"--densities", "a density in kg/m3 (> 0)", 0.0,
                                                true, core::PhysicalLimits::max_density_kg_m3, 1});
  else
    f.densities_kg_m3 = {
        o.density_kg_m3
            ? *o.density_kg_m3
            : core::computeRecipeSummary(loadRecipe(o.family, ctx)).fresh_density_kg_m3};
  f.yield_stresses_pa =
      o.yield_stress_pa
          ? parseGrid(*o.yield_stress_pa, {"--yield-stress-pa", "a yield stress in Pa (>= 0)", 0.0,
                                           false, core::PhysicalLimits::max_yield_stress_pa, 1})
          : std::vector<double>{f.slump.solver.yield_stress_pa};
  for (sim::SceneParams* p :
       {static_cast<sim::SceneParams*>(&f.slump), static_cast<sim::SceneParams*>(&f.lbox)}) {
    if (o.particles) p->particles = *o.particles;
    if (o.spacing_mm) p->spacing_m = 1e-3 * *o.spacing_mm;
    if (o.until_s) p->run.until_s = *o.until_s;
  }
  // A table reads the slump flow's t500 alone: without --until its runs end at 500 mm.
  if (!o.until_s) f.slump.end_spread_m = sim::kT500Spread_m;
  const fs::path defaults = fs::path(ctx.dataDir()) / "sim" / "defaults.json";
  if (fs::exists(defaults)) f.defaults_text = readTextFile(defaults.string(), "sim defaults");
  return f;
}

std::vector<TableRun> planTableRuns(const TablesCommandOptions& o, const TableFamily& f) {
  std::vector<std::string> tests;
  std::stringstream ss(o.tests);
  for (std::string t; std::getline(ss, t, ',');) {
    if (t != "slump" && t != "lbox")
      throw core::UsageError("--tests " + o.tests + ": " + t + " is not slump or lbox");
    tests.push_back(t);
  }
  const std::vector<double> viscosities = parseViscosityGrid(o.viscosities);
  std::vector<TableRun> runs;
  for (const std::string& t : tests)
    for (double rho : f.densities_kg_m3)
      for (double tau : f.yield_stresses_pa)
        for (double v : viscosities) {
          const sim::SceneParams& p =
              t == "slump" ? static_cast<const sim::SceneParams&>(f.slump) : f.lbox;
          TableRun r{t, rho, tau, v, json::object(), ""};
          r.key_inputs = {{"engine_version", checkpointEngineVersion()},
                          {"scene", t},
                          {"density_kg_m3", rho},
                          {"plastic_viscosity_pa_s", v},
                          {"yield_stress_pa", tau},
                          {"particles", p.particles},
                          {"generation", p.generation},
                          {"seed", p.seed},
                          {"bars", t == "lbox" ? o.bars : 0},
                          {"until_s", p.run.until_s},
                          {"sim_defaults_fnv", fnvHex(f.defaults_text)}};
          // only where given: the keys of the runs built by particle count stay as they were
          if (p.spacing_m > 0) r.key_inputs["spacing_mm"] = 1e3 * p.spacing_m;
          if (t == "slump" && f.slump.end_spread_m > 0)
            r.key_inputs["end_spread_mm"] = 1e3 * f.slump.end_spread_m;
          r.key = fnvHex(r.key_inputs.dump());
          runs.push_back(r);
        }
  return runs;
}

std::optional<SimulationRunRecord> storedTableRun(const Database& db, const std::string& key) {
  for (const auto& run : db.listSimulationRuns()) {
    const json p = json::parse(run.parameters_json, nullptr, false);
    if (p.is_object() && p.value("table_run_key", "") == key) return run;
  }
  return std::nullopt;
}

namespace {
/// The run's material in the scene's parameters.
void setMaterial(const TableRun& r, sim::SceneParams& p) {
  p.solver.density_kg_m3 = r.density_kg_m3;
  p.solver.yield_stress_pa = r.yield_stress_pa;
  p.solver.plastic_viscosity_pa_s = r.viscosity_pa_s;
}
}  // namespace

std::optional<json> runTableRun(const TableRun& r, const TableFamily& f, const std::string& dir,
                                double every_s, const sim::ProgressCallback& progress,
                                double& wall_s, long& steps) {
  sim::RunCheckpoints cp;
  cp.every_s = every_s;
  CheckpointHeader h;
  h.scene = r.scene;
  h.command_line = {"tables", "build", r.key};
  h.recipe = r.key_inputs;
  cp.write = [h, dir](const std::string& state, double t, long n) mutable {
    h.time_s = t;
    h.steps = n;
    writeCheckpoint(dir, h, state);
  };
  if (fs::exists(fs::path(dir) / kCheckpointFile)) cp.resume_state = readCheckpoint(dir).state;
  json out;
  sim::RunResult common;
  if (r.scene == "slump") {
    sim::SlumpFlowParams p = f.slump;
    setMaterial(r, p);
    const sim::SlumpFlowResult res = sim::runSlumpFlow(p, progress, {}, cp);
    common = res;
    out["t500_s"] = optionalJson(res.t500_s);
  } else {
    sim::LBoxParams p = f.lbox;
    setMaterial(r, p);
    const sim::LBoxResult res = sim::runLBox(p, progress, {}, cp);
    common = res;
    out["lbox_t200_s"] = optionalJson(res.t200_s);
    out["lbox_t400_s"] = optionalJson(res.t400_s);
    out["lbox_level_off_s"] = optionalJson(res.level_off_s);
  }
  wall_s = common.wall_time_s;
  steps = common.steps;
  if (common.interrupted) return std::nullopt;
  return out;
}

std::int64_t storeTableRun(Database& db, const TableRun& r, const std::string& table,
                           const json& result, long steps, double wall_s, const json& extra) {
  SimulationRunRecord rec;
  rec.scene = r.scene;
  json params = r.key_inputs;
  params["table_run_key"] = r.key;
  params["table"] = table;
  for (const auto& [k, v] : extra.items()) params[k] = v;
  rec.parameters_json = params.dump();
  json res = result;
  res["steps"] = steps;
  rec.results_json = res.dump();
  rec.wall_time_s = wall_s;
  return db.storeSimulationRun(rec);
}

json assembleTable(const std::string& name, const TableFamily& f, const std::vector<TableRun>& runs,
                   const std::vector<json>& results, const std::vector<std::int64_t>& ids,
                   const std::vector<double>& walls) {
  // the rows: every density, yield stress and viscosity, in the order of the first runs
  std::vector<std::array<double, 3>> rows;
  std::vector<std::size_t> rowOf(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::array<double, 3> row{runs[i].density_kg_m3, runs[i].yield_stress_pa,
                                    runs[i].viscosity_pa_s};
    const auto it = std::find(rows.begin(), rows.end(), row);
    rowOf[i] = static_cast<std::size_t>(it - rows.begin());
    if (it == rows.end()) rows.push_back(row);
  }
  json t;
  t["name"] = name;
  t["source"] = "sccmix tables build " + name + ", engine " + checkpointEngineVersion();
  const bool oneFamily = f.densities_kg_m3.size() == 1 && f.yield_stresses_pa.size() == 1;
  for (int c = 0; c < 3; ++c) {
    static const char* const kColumns[] = {"density_kg_m3", "yield_stress_pa",
                                           "plastic_viscosity_pa_s"};
    json column = json::array();
    for (const auto& row : rows) column.push_back(row[static_cast<std::size_t>(c)]);
    t[kColumns[c]] = oneFamily && c < 2 ? column[0] : column;
  }
  json provenance = json::array();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (const auto& [k, v] : results[i].items()) {
      if (k == "steps") continue;
      if (!t.contains(k)) t[k] = json(std::vector<json>(rows.size(), nullptr));
      t[k][rowOf[i]] = v;
    }
    provenance.push_back({{"run_id", "run:" + std::to_string(ids[i])},
                          {"scene", runs[i].scene},
                          {"plastic_viscosity_pa_s", runs[i].viscosity_pa_s},
                          {"key", runs[i].key},
                          {"wall_time_s", walls[i]},
                          {"inputs", runs[i].key_inputs}});
  }
  t["provenance"] = {{"engine_version", checkpointEngineVersion()}, {"runs", provenance}};
  return t;
}

std::int64_t storeTable(Database& db, const json& table) {
  const std::string name = table["name"].get<std::string>();
  for (const auto& [k, v] : table.items())
    if (v.is_array())
      for (const auto& x : v)
        if (x.is_null())
          throw core::CommandFailed("table " + name + ": column " + k +
                                        " has a run that did not reach its mark (null); the "
                                        "runs are stored, the table is not",
                                    core::ExitCode::Infeasible);
  correlationTableFromJson(table, "table " + name);  // the checks every table passes
  CorrelationTableRecord rec;
  rec.name = name;
  rec.source = table["source"];
  rec.json = table.dump();
  return db.upsertCorrelationTable(rec);
}

}  // namespace sccmix::app

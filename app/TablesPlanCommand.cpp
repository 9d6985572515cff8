#include "TablesPlanCommand.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "Checkpoint.h"
#include "Database.h"
#include "JsonFile.h"
#include "SimulateCommon.h"
#include "TableBuild.h"
#include "TablesCommand.h"
#include "core/Errors.h"
#include "core/Recipe.h"

namespace sccmix::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kPlanFormat = "sccmix.table-plan/1";

/// The options that decide the runs, as a plan (and every task's stored run) keeps them.
json optionsJson(const TablesCommandOptions& o, const TableFamily& f) {
  json j = {{"name", o.name},
            {"densities_kg_m3", gridText(f.densities_kg_m3)},
            {"yield_stresses_pa", gridText(f.yield_stresses_pa)},
            {"viscosities", o.viscosities},
            {"tests", o.tests},
            {"bars", o.bars},
            {"checkpoint_every_s", o.checkpoint_every_s}};
  j["particles"] = o.particles ? json(*o.particles) : json(nullptr);
  j["spacing_mm"] = o.spacing_mm ? json(*o.spacing_mm) : json(nullptr);
  j["until_s"] = o.until_s ? json(*o.until_s) : json(nullptr);
  return j;
}

TablesCommandOptions optionsFromJson(const json& j, const std::string& source) {
  TablesCommandOptions o;
  try {
    o.name = j.at("name").get<std::string>();
    o.densities = j.at("densities_kg_m3").get<std::string>();
    o.yield_stress_pa = j.at("yield_stresses_pa").get<std::string>();
    o.viscosities = j.at("viscosities").get<std::string>();
    o.tests = j.at("tests").get<std::string>();
    o.bars = j.at("bars").get<int>();
    o.checkpoint_every_s = j.at("checkpoint_every_s").get<double>();
    if (!j.at("particles").is_null()) o.particles = j.at("particles").get<int>();
    if (!j.at("spacing_mm").is_null()) o.spacing_mm = j.at("spacing_mm").get<double>();
    if (!j.at("until_s").is_null()) o.until_s = j.at("until_s").get<double>();
  } catch (const json::exception& e) {
    throw core::FileError(source + ": not a table plan's options (" + e.what() + ")");
  }
  return o;
}

void runTablesPlan(const TablesCommandOptions& o, const std::string& out, const AppContext& ctx) {
  const TableFamily f = makeTableFamily(o, ctx);
  const std::vector<TableRun> runs = planTableRuns(o, f);
  checkOutputFile(out, "the plan");
  json tasks = json::array();
  for (std::size_t k = 0; k < runs.size(); ++k)
    tasks.push_back({{"task", k},
                     {"scene", runs[k].scene},
                     {"plastic_viscosity_pa_s", runs[k].viscosity_pa_s},
                     {"key", runs[k].key}});
  const json plan = {{"format", kPlanFormat},
                     {"engine_version", checkpointEngineVersion()},
                     {"options", optionsJson(o, f)},
                     {"tasks", tasks}};
  writeFileAtomically(out, plan.dump(2) + "\n");
  std::cout << "plan " << o.name << ": " << runs.size() << " tasks (0.." << runs.size() - 1
            << ") in " << out << "\n";
}

/// The plan's options and runs, recomputed here; throws FileError when a task's key is not the
/// one this sccmix computes (another engine version or data/sim/defaults.json).
std::pair<TablesCommandOptions, std::vector<TableRun>> loadPlan(const std::string& path,
                                                                const AppContext& ctx) {
  const json plan = parseJsonText(readTextFile(path, "table plan"), path);
  if (!plan.is_object() || plan.value("format", "") != kPlanFormat)
    throw core::FileError(path + ": not a table plan (format " + kPlanFormat + ")");
  const TablesCommandOptions o = optionsFromJson(plan.at("options"), path);
  const std::vector<TableRun> runs = planTableRuns(o, makeTableFamily(o, ctx));
  const json& tasks = plan.at("tasks");
  if (!tasks.is_array() || tasks.size() != runs.size())
    throw core::FileError(path + ": " + std::to_string(tasks.size()) + " tasks, but its options " +
                          "give " + std::to_string(runs.size()) + " runs");
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (tasks[k].value("key", "") != runs[k].key)
      throw core::FileError(path + ": task " + std::to_string(k) + " has key " +
                            tasks[k].value("key", "") + ", this sccmix computes " + runs[k].key +
                            " (engine " + checkpointEngineVersion() +
                            "): the plan was made by another engine version or other "
                            "data/sim/defaults.json");
  return {o, runs};
}

void runTablesTask(const std::string& planPath, long task, const AppContext& ctx) {
  const auto [o, runs] = loadPlan(planPath, ctx);
  if (task < 0 || task >= static_cast<long>(runs.size()))
    throw core::UsageError("--task " + std::to_string(task) + ": the plan has tasks 0.." +
                           std::to_string(runs.size() - 1));
  const TableRun& r = runs[static_cast<std::size_t>(task)];
  const TableFamily f = makeTableFamily(o, ctx);
  auto db = openProjectDatabase(ctx);
  json out = {{"task", task}, {"key", r.key}, {"scene", r.scene}};
  if (const auto s = storedTableRun(*db, r.key)) {
    out["run_id"] = "run:" + std::to_string(s->id);
    out["ran"] = false;
    std::cout << out.dump() << "\n";
    return;
  }
  const std::string dir = (fs::path(ctx.dbPath() + ".tables") / r.key).string();
  StopSignals signals;
  double wall_s = 0;
  long steps = 0;
  const bool quiet = ctx.options().quiet;
  const auto result = runTableRun(
      r, f, dir, o.checkpoint_every_s,
      [quiet](const sim::RunProgress& g) {
        if (!quiet && g.steps % 100 == 0)
          std::fprintf(stderr, "t %.2f s, %.0f mm\n", g.time_s, 1e3 * g.length_m);
        return stopSignal() == 0;
      },
      wall_s, steps);
  if (!result) {
    const bool term = stopSignal() == SIGTERM;
    throw core::CommandFailed(
        std::string(term ? "terminated (SIGTERM)" : "interrupted") + ": task " +
            std::to_string(task) + " goes on from its checkpoint when it is run again",
        core::ExitCode(term ? core::ExitCode::Terminated : core::ExitCode::Interrupted));
  }
  const std::int64_t id = storeTableRun(*db, r, o.name, *result, steps, wall_s,
                                        {{"table_task", task}, {"table_plan", optionsJson(o, f)}});
  std::error_code ec;
  fs::remove_all(dir, ec);
  out["run_id"] = "run:" + std::to_string(id);
  out["ran"] = true;
  out["wall_time_s"] = wall_s;
  std::cout << out.dump() << "\n";
}

/// The plan options stored with the table's runs in the task databases (all the same).
TablesCommandOptions planOfStoredRuns(const std::string& name,
                                      const std::vector<SimulationRunRecord>& runs) {
  std::optional<json> plan;
  for (const auto& r : runs) {
    const json p = json::parse(r.parameters_json, nullptr, false);
    if (!p.is_object() || p.value("table", "") != name || !p.contains("table_plan")) continue;
    if (plan && *plan != p["table_plan"])
      throw core::FileError("merge " + name + ": the databases hold runs of two different plans");
    plan = p["table_plan"];
  }
  if (!plan) throw core::FileError("merge " + name + ": no run of table " + name + " in them");
  return optionsFromJson(*plan, "merge " + name);
}

void runTablesMerge(const std::string& name, const std::vector<std::string>& paths,
                    const AppContext& ctx) {
  std::vector<SimulationRunRecord> found;
  for (const std::string& p : paths) {
    if (!fs::is_regular_file(p)) throw core::FileError(p + ": no such database");
    const Database task(p, Database::Access::ReadOnly);
    for (auto& r : task.listSimulationRuns()) found.push_back(r);
  }
  const TablesCommandOptions o = planOfStoredRuns(name, found);
  const TableFamily f = makeTableFamily(o, ctx);
  const std::vector<TableRun> runs = planTableRuns(o, f);
  auto db = openProjectDatabase(ctx);
  std::vector<json> results(runs.size());
  std::vector<std::int64_t> ids(runs.size(), 0);
  std::vector<double> walls(runs.size(), 0);
  std::vector<std::string> missing;
  int copied = 0;
  db->transaction([&] {
    for (std::size_t k = 0; k < runs.size(); ++k) {
      std::optional<SimulationRunRecord> s = storedTableRun(*db, runs[k].key);
      if (!s) {
        const auto it = std::find_if(found.begin(), found.end(), [&](const auto& r) {
          return json::parse(r.parameters_json, nullptr, false).value("table_run_key", "") ==
                 runs[k].key;
        });
        if (it == found.end()) {
          missing.push_back(std::to_string(k));
          continue;
        }
        s = *it;
        s->recipe_id.reset();
        s->id = db->storeSimulationRun(*s);
        ++copied;
      }
      results[k] = json::parse(s->results_json);
      ids[k] = s->id;
      walls[k] = s->wall_time_s;
    }
    if (!missing.empty()) {
      std::string list;
      for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
      throw core::FileError("merge " + name + ": tasks " + list + " of " +
                            std::to_string(runs.size()) + " are in none of the databases");
    }
    storeTable(*db, assembleTable(name, f, runs, results, ids, walls));
  });
  std::cout << "table " << name << ": " << runs.size() << " runs, " << copied << " copied into "
            << ctx.dbPath() << "\n";
}

}  // namespace

void setupTablesPlanCommands(CLI::App& tables, AppContext& ctx) {
  auto o = std::make_shared<TablesCommandOptions>();
  auto out = std::make_shared<std::string>();
  auto* plan = tables.add_subcommand(
      "plan", "Write a build's runs as tasks for a batch scheduler (tables run, tables merge)");
  addTableGridOptions(plan, o.get());
  plan->add_option("--out", *out, "The plan file (JSON)")->required();
  plan->callback([o, out, &ctx] { runTablesPlan(*o, *out, ctx); });

  auto planPath = std::make_shared<std::string>();
  auto task = std::make_shared<long>(0);
  auto* run = tables.add_subcommand("run", "Run one task of a plan into the database --db");
  run->add_option("PLAN", *planPath, "The plan file of tables plan")->required();
  run->add_option("--task", *task, "The task, 0-based ($SLURM_ARRAY_TASK_ID)")->required();
  run->callback([planPath, task, &ctx] { runTablesTask(*planPath, *task, ctx); });

  auto name = std::make_shared<std::string>();
  auto dbs = std::make_shared<std::vector<std::string>>();
  auto* merge = tables.add_subcommand(
      "merge", "Copy a plan's runs from the task databases into --db and store the table");
  merge->add_option("NAME", *name, "The table's name")->required();
  merge->add_option("DB", *dbs, "The task databases")->required();
  merge->callback([name, dbs, &ctx] { runTablesMerge(*name, *dbs, ctx); });
}

}  // namespace sccmix::app

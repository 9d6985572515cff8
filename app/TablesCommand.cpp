#include "TablesCommand.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "Checkpoint.h"
#include "DataFiles.h"
#include "Database.h"
#include "JsonFile.h"
#include "OptionChecks.h"
#include "SimDefaults.h"
#include "SimulateCommon.h"
#include "TablesFitCommand.h"
#include "TextTable.h"
#include "core/Errors.h"
#include "core/Recipe.h"
#include "sim/scenes/LBoxScene.h"
#include "sim/scenes/SlumpFlowScene.h"

namespace sccmix::app {

namespace fs = std::filesystem;
namespace sim = sccmix::sim;
using nlohmann::json;

std::vector<double> parseViscosityGrid(const std::string& text) {
  auto number = [&text](const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v) || !(v > 0) ||
        v > core::PhysicalLimits::max_paste_viscosity_pa_s * 100)
      throw core::UsageError("--viscosities " + text + ": " + s +
                             " is not a plastic viscosity in Pa s (> 0)");
    return v;
  };
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
    if (parts.size() != 3) throw core::UsageError("--viscosities " + text + ": give A:B:STEP");
    const double a = number(parts[0]), b = number(parts[1]), step = number(parts[2]);
    if (b < a) throw core::UsageError("--viscosities " + text + ": B must be >= A");
    constexpr double kRounding = 1e-9;  // B itself belongs to the grid up to rounding
    for (int k = 0; a + k * step <= b * (1 + kRounding); ++k) out.push_back(a + k * step);
  } else {
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ',');) out.push_back(number(p));
  }
  for (std::size_t i = 1; i < out.size(); ++i)
    if (!(out[i] > out[i - 1]))
      throw core::UsageError("--viscosities " + text + ": the viscosities must increase");
  if (out.size() < 2)
    throw core::UsageError("--viscosities " + text + ": a table needs two or more");
  return out;
}

namespace {

/// One run of a build: a scene at one plastic viscosity.
struct TableRun {
  std::string scene;  ///< "slump" or "lbox"
  double viscosity_pa_s = 0;
  json key_inputs;  ///< everything its result depends on
  std::string key;  ///< hash of key_inputs
};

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

/// The family's material and the scenes' parameters, as every run of the build takes them.
struct Family {
  double density_kg_m3 = 0, yield_stress_pa = 0;
  sim::SlumpFlowParams slump;
  sim::LBoxParams lbox;
  std::string defaults_text;  ///< data/sim/defaults.json as read (part of every key)
};

Family makeFamily(const TablesCommandOptions& o, const AppContext& ctx) {
  Family f;
  const SimDefaults& d = loadSimDefaults(ctx);
  f.slump = d.slump;
  f.lbox = d.lbox;
  f.lbox.bars = o.bars;
  f.density_kg_m3 = o.density_kg_m3
                        ? *o.density_kg_m3
                        : core::computeRecipeSummary(loadRecipe(o.family, ctx)).fresh_density_kg_m3;
  f.yield_stress_pa = o.yield_stress_pa.value_or(f.slump.solver.yield_stress_pa);
  for (sim::SceneParams* p :
       {static_cast<sim::SceneParams*>(&f.slump), static_cast<sim::SceneParams*>(&f.lbox)}) {
    p->solver.density_kg_m3 = f.density_kg_m3;
    p->solver.yield_stress_pa = f.yield_stress_pa;
    if (o.particles) p->particles = *o.particles;
    if (o.until_s) p->run.until_s = *o.until_s;
  }
  const fs::path defaults = fs::path(ctx.dataDir()) / "sim" / "defaults.json";
  if (fs::exists(defaults)) f.defaults_text = readTextFile(defaults.string(), "sim defaults");
  return f;
}

std::vector<TableRun> planRuns(const TablesCommandOptions& o, const Family& f) {
  std::vector<std::string> tests;
  std::stringstream ss(o.tests);
  for (std::string t; std::getline(ss, t, ',');) {
    if (t != "slump" && t != "lbox")
      throw core::UsageError("--tests " + o.tests + ": " + t + " is not slump or lbox");
    tests.push_back(t);
  }
  std::vector<TableRun> runs;
  for (const std::string& t : tests)
    for (double v : parseViscosityGrid(o.viscosities)) {
      const sim::SceneParams& p =
          t == "slump" ? static_cast<const sim::SceneParams&>(f.slump) : f.lbox;
      TableRun r{t, v, json::object(), ""};
      r.key_inputs = {{"engine_version", checkpointEngineVersion()},
                      {"scene", t},
                      {"density_kg_m3", f.density_kg_m3},
                      {"plastic_viscosity_pa_s", v},
                      {"yield_stress_pa", f.yield_stress_pa},
                      {"particles", p.particles},
                      {"generation", p.generation},
                      {"seed", p.seed},
                      {"bars", t == "lbox" ? o.bars : 0},
                      {"until_s", p.run.until_s},
                      {"sim_defaults_fnv", fnvHex(f.defaults_text)}};
      r.key = fnvHex(r.key_inputs.dump());
      runs.push_back(r);
    }
  return runs;
}

/// The stored result of a finished run of this key, if any.
std::optional<SimulationRunRecord> storedRun(const Database& db, const std::string& key) {
  for (const auto& run : db.listSimulationRuns()) {
    const json p = json::parse(run.parameters_json, nullptr, false);
    if (p.is_object() && p.value("table_run_key", "") == key) return run;
  }
  return std::nullopt;
}

/// Runs one scene of the build with checkpoints in dir, from its checkpoint if one is there.
/// Returns the result's keys for the table (t500_s or the L-box times), or nullopt when
/// stopped by a signal (the checkpoint stays).
std::optional<json> runOne(const TableRun& r, const Family& f, const std::string& dir,
                           double every_s, const sim::ProgressCallback& progress, double& wall_s,
                           long& steps) {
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
    p.solver.plastic_viscosity_pa_s = r.viscosity_pa_s;
    const sim::SlumpFlowResult res = sim::runSlumpFlow(p, progress, {}, cp);
    common = res;
    out["t500_s"] = optionalJson(res.t500_s);
  } else {
    sim::LBoxParams p = f.lbox;
    p.solver.plastic_viscosity_pa_s = r.viscosity_pa_s;
    const sim::LBoxResult res = sim::runLBox(p, progress, {}, cp);
    common = res;
    out["lbox_t200_s"] = optionalJson(res.t200_s);
    out["lbox_t400_s"] = optionalJson(res.t400_s);
    out["lbox_level_off_s"] = optionalJson(res.level_off_s);
  }
  wall_s = common.wall_time_s;
  steps = common.steps;
  const bool interrupted = common.interrupted;
  if (interrupted) return std::nullopt;
  return out;
}

}  // namespace

namespace {

/// The table of the finished runs: one column per scene's times, rows by viscosity.
json assembleTable(const std::string& name, const Family& f, const std::vector<TableRun>& runs,
                   const std::vector<json>& results, const std::vector<std::int64_t>& ids,
                   const std::vector<double>& walls) {
  json t;
  t["name"] = name;
  t["source"] = "sccmix tables build, engine " + checkpointEngineVersion();
  t["density_kg_m3"] = f.density_kg_m3;
  t["yield_stress_pa"] = f.yield_stress_pa;
  std::vector<double> visc;
  for (const auto& r : runs)
    if (std::find(visc.begin(), visc.end(), r.viscosity_pa_s) == visc.end())
      visc.push_back(r.viscosity_pa_s);
  t["plastic_viscosity_pa_s"] = visc;
  json provenance = json::array();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (const auto& [k, v] : results[i].items()) {
      if (!t.contains(k)) t[k] = json::array();
      t[k].push_back(v);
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

sim::ProgressCallback buildProgress(const AppContext& ctx, std::size_t k, std::size_t n,
                                    const TableRun& r, const std::string& eta) {
  auto last = std::make_shared<double>(-1.0);
  const bool quiet = ctx.options().quiet;
  return [=](const sim::RunProgress& g) {
    if (!quiet && g.time_s - *last >= 0.5) {
      *last = g.time_s;
      std::fprintf(stderr, "run %zu/%zu (%s, %.4g Pa s): t %.2f s, %.0f mm, build ETA %s\n", k + 1,
                   n, r.scene.c_str(), r.viscosity_pa_s, g.time_s, 1e3 * g.length_m, eta.c_str());
    }
    return stopSignal() == 0;
  };
}

}  // namespace

void runTablesBuild(const TablesCommandOptions& o, const AppContext& ctx) {
  const Family f = makeFamily(o, ctx);
  const std::vector<TableRun> runs = planRuns(o, f);
  auto db = openProjectDatabase(ctx);
  const std::string checkpoints = ctx.dbPath() + ".tables";
  std::vector<json> results(runs.size());
  std::vector<std::int64_t> ids(runs.size(), 0);
  std::vector<double> walls(runs.size(), 0);
  int ran = 0, reused = 0, resumed = 0;
  double wallThisBuild = 0;
  StopSignals signals;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const TableRun& r = runs[k];
    if (const auto s = storedRun(*db, r.key)) {
      results[k] = json::parse(s->results_json);
      ids[k] = s->id;
      walls[k] = s->wall_time_s;
      ++reused;
      continue;
    }
    const std::string dir = (fs::path(checkpoints) / r.key).string();
    resumed += fs::exists(fs::path(dir) / kCheckpointFile) ? 1 : 0;
    const std::string eta =
        ran > 0
            ? core::formatNumber(wallThisBuild / ran * static_cast<double>(runs.size() - k)) + " s"
            : "—";
    long steps = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const auto out = runOne(r, f, dir, o.checkpoint_every_s,
                            buildProgress(ctx, k, runs.size(), r, eta), walls[k], steps);
    wallThisBuild += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!out) {
      const bool term = stopSignal() == SIGTERM;
      throw core::CommandFailed(
          std::string(term ? "terminated (SIGTERM)" : "interrupted") + ": " + std::to_string(k) +
              " of " + std::to_string(runs.size()) + " runs are stored; run " +
              std::to_string(k + 1) + " goes on from its checkpoint when the build is run again",
          core::ExitCode(term ? core::ExitCode::Terminated : core::ExitCode::Interrupted));
    }
    SimulationRunRecord rec;
    rec.scene = r.scene;
    json params = r.key_inputs;
    params["table_run_key"] = r.key;
    params["table"] = o.name;
    rec.parameters_json = params.dump();
    json res = *out;
    res["steps"] = steps;
    rec.results_json = res.dump();
    rec.wall_time_s = walls[k];
    ids[k] = db->storeSimulationRun(rec);
    results[k] = *out;
    ++ran;
    std::error_code ec;
    fs::remove_all(dir, ec);  // the run is stored: its checkpoint is no longer needed
  }
  const json table = assembleTable(o.name, f, runs, results, ids, walls);
  for (const auto& [k, v] : table.items())
    if (v.is_array())
      for (const auto& x : v)
        if (x.is_null())
          throw core::CommandFailed("table " + o.name + ": column " + k +
                                        " has a run that did not reach its mark (null); the "
                                        "runs are stored, the table is not",
                                    core::ExitCode::Infeasible);
  correlationTableFromJson(table, "table " + o.name);  // the checks every table passes
  CorrelationTableRecord rec;
  rec.name = o.name;
  rec.source = table["source"];
  rec.json = table.dump();
  const std::int64_t id = db->upsertCorrelationTable(rec);
  json out = {{"table_id", "table:" + std::to_string(id)},
              {"name", o.name},
              {"runs", runs.size()},
              {"ran", ran},
              {"reused", reused},
              {"resumed_from_checkpoint", resumed},
              {"table", table}};
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << "table " << o.name << " (table:" << id << "): " << runs.size() << " runs, " << ran
            << " run now (" << resumed << " from a checkpoint), " << reused << " already stored"
            << (ran == 0 ? " - nothing to do" : "") << "\n";
  std::cout << table.dump(2) << "\n";
}

namespace {

void runTablesList(const AppContext& ctx) {
  auto db = openProjectDatabase(ctx, DbUse::Read);
  TextTable t({"id", "name", "source", "created"});
  for (const auto& r : db->listCorrelationTables())
    t.addRow({"table:" + std::to_string(r.id), r.name, r.source, r.created_utc});
  std::cout << t.str();
}

json storedTable(const std::string& name, const AppContext& ctx) {
  auto db = openProjectDatabase(ctx, DbUse::Read);
  const auto r = db->correlationTable(name);
  if (!r) throw core::FileError("no table " + name + " in " + ctx.dbPath());
  return parseJsonText(r->json, "table " + name);
}

}  // namespace

void setupTablesCommand(CLI::App& parent, AppContext& ctx) {
  auto* tables = parent.add_subcommand(
      "tables", "Correlation tables built by the engine: build, list, show, export, delete");
  tables->require_subcommand(1);
  auto o = std::make_shared<TablesCommandOptions>();
  auto* build = tables->add_subcommand(
      "build", "Run the engine over a grid of plastic viscosities and store the table");
  build->add_option("NAME", o->name, "The table's name")->required();
  build->add_option("--family", o->family, "Recipe whose fresh density the family takes")
      ->capture_default_str();
  build->add_option("--density-kg-m3", o->density_kg_m3, "The family's density (kg/m3)")
      ->check(checks::positive("kg/m3", core::PhysicalLimits::max_density_kg_m3));
  build
      ->add_option("--yield-stress-pa", o->yield_stress_pa,
                   "The family's yield stress in Pa (default: the scenes')")
      ->check(checks::nonNegative("Pa"));
  build->add_option("--viscosities", o->viscosities, "A:B:STEP or V1,V2,... in Pa s")
      ->capture_default_str();
  build->add_option("--tests", o->tests, "slump, lbox or slump,lbox")->capture_default_str();
  build->add_option("--bars", o->bars, "L-box bars (2 or 3)")
      ->check(CLI::IsMember({2, 3}))
      ->capture_default_str();
  build->add_option("--particles", o->particles, "Particles per run (default: the scenes')")
      ->check(checks::integerRange(200, 5000000));
  build
      ->add_option("--until", o->until_s,
                   "Every run to this simulated time in s (default: to its end criterion)")
      ->check(checks::positive("s"));
  build
      ->add_option("--checkpoint-every", o->checkpoint_every_s,
                   "Simulated s between the checkpoints of a run (DB.tables/KEY/)")
      ->check(checks::positive("s"))
      ->capture_default_str();
  build->add_flag("--json", o->json, "JSON output");
  build->callback([o, &ctx] { runTablesBuild(*o, ctx); });

  setupTablesFitCommand(*tables, ctx);
  tables->add_subcommand("list", "The stored tables")->callback([&ctx] { runTablesList(ctx); });
  auto name = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto* show = tables->add_subcommand("show", "A stored table as JSON");
  show->add_option("NAME", *name, "The table's name")->required();
  show->callback([name, &ctx] { std::cout << storedTable(*name, ctx).dump(2) << "\n"; });
  auto* exp = tables->add_subcommand("export", "A stored table in the format of data/tables/");
  exp->add_option("NAME", *name, "The table's name")->required();
  exp->add_option("--out", *out, "Output file (written atomically; default: stdout)");
  exp->callback([name, out, &ctx] {
    const std::string text = storedTable(*name, ctx).dump(2) + "\n";
    if (out->empty())
      std::cout << text;
    else
      writeFileAtomically(*out, text);
  });
  auto* del = tables->add_subcommand("delete", "Delete a stored table (its runs stay)");
  del->add_option("NAME", *name, "The table's name")->required();
  del->callback([name, &ctx] {
    if (!openProjectDatabase(ctx)->deleteCorrelationTable(*name))
      throw core::FileError("no table " + *name + " in " + ctx.dbPath());
    std::cout << "deleted table " << *name << "\n";
  });
}

}  // namespace sccmix::app

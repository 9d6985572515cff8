#include "TablesCommand.h"

#include <algorithm>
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
#include "TableBuild.h"
#include "TableBuildJobs.h"
#include "TablesFitCommand.h"
#include "TablesPlanCommand.h"
#include "TextTable.h"
#include "core/Errors.h"
#include "core/Recipe.h"
#include "sim/scenes/LBoxScene.h"
#include "sim/scenes/SlumpFlowScene.h"

namespace sccmix::app {

namespace fs = std::filesystem;
namespace sim = sccmix::sim;
using nlohmann::json;

std::vector<double> parseGrid(const std::string& text, const GridSpec& spec) {
  const std::string field = spec.flag + " " + text;
  auto number = [&](const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v) || v < spec.min ||
        (spec.min_exclusive && !(v > spec.min)) || v > spec.max)
      throw core::UsageError(field + ": " + s + " is not " + spec.what);
    return v;
  };
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
    if (parts.size() != 3) throw core::UsageError(field + ": give A:B:STEP");
    const double a = number(parts[0]), b = number(parts[1]), step = number(parts[2]);
    if (b < a) throw core::UsageError(field + ": B must be >= A");
    if (!(step > 0)) throw core::UsageError(field + ": STEP must be > 0");
    // a build runs every value: far fewer than this, but a typo must not allocate for ever
    constexpr double kMaxGridValues = 10000;
    if ((b - a) / step + 1 > kMaxGridValues)
      throw core::UsageError(field + ": more than " + core::formatNumber(kMaxGridValues) +
                             " values");
    constexpr double kRounding = 1e-9;  // B itself belongs to the grid up to rounding
    for (int k = 0; a + k * step <= b + kRounding * std::max(1.0, std::abs(b)); ++k)
      out.push_back(a + k * step);
  } else {
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ',');) out.push_back(number(p));
  }
  for (std::size_t i = 1; i < out.size(); ++i)
    if (!(out[i] > out[i - 1])) throw core::UsageError(field + ": the values must increase");
  if (out.size() < spec.min_count)
    throw core::UsageError(field + ": give " + std::to_string(spec.min_count) + " or more");
  return out;
}

std::vector<double> parseViscosityGrid(const std::string& text) {
  return parseGrid(text, {"--viscosities", "a plastic viscosity in Pa s (> 0)", 0.0, true,
                          core::PhysicalLimits::max_paste_viscosity_pa_s * 100, 2});
}

std::string gridText(const std::vector<double>& values) {
  std::string out;
  char buf[32];
  for (double v : values) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out += (out.empty() ? "" : ",") + std::string(buf);
  }
  return out;
}

namespace {

/// "3", "3 and 5", "3, 5 and 6": the runs (0-based plan indices) 1-based.
std::string runList(const std::vector<std::size_t>& runs) {
  std::string out;
  for (std::size_t i = 0; i < runs.size(); ++i)
    out += (i == 0 ? "" : i + 1 == runs.size() ? " and " : ", ") + std::to_string(runs[i] + 1);
  return out;
}

/// The error of a build stopped by a signal with `stored` of `total` runs stored.
core::CommandFailed stoppedBuild(std::size_t stored, std::size_t total,
                                 const std::vector<std::size_t>& stopped) {
  const bool term = stopSignal() == SIGTERM;
  const bool many = stopped.size() > 1;
  std::string message = std::string(term ? "terminated (SIGTERM)" : "interrupted") + ": " +
                        std::to_string(stored) + " of " + std::to_string(total) +
                        " runs are stored";
  if (!stopped.empty())
    message += std::string("; run") + (many ? "s " : " ") + runList(stopped) +
               (many ? " go on from their checkpoints" : " goes on from its checkpoint") +
               " when the build is run again";
  return core::CommandFailed(
      message, core::ExitCode(term ? core::ExitCode::Terminated : core::ExitCode::Interrupted));
}

}  // namespace

void runTablesBuild(const TablesCommandOptions& o, const AppContext& ctx) {
  const TableFamily f = makeTableFamily(o, ctx);
  const std::vector<TableRun> runs = planTableRuns(o, f);
  auto db = openProjectDatabase(ctx);
  TableBuildRuns built{std::vector<json>(runs.size()), std::vector<std::int64_t>(runs.size(), 0),
                       std::vector<double>(runs.size(), 0)};
  std::vector<std::size_t> pending;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (const auto s = storedTableRun(*db, runs[k].key)) {
      built.results[k] = json::parse(s->results_json);
      built.ids[k] = s->id;
      built.walls[k] = s->wall_time_s;
    } else {
      pending.push_back(k);
    }
  }
  // With several workers the L-box's runs go first: each costs several slump runs, and taken
  // last one of them would leave the other workers idle at the end. The table keeps the plan's
  // order whatever the order of the runs.
  if (o.jobs > 1)
    std::stable_partition(pending.begin(), pending.end(),
                          [&](std::size_t k) { return runs[k].scene == "lbox"; });
  const std::size_t reused = runs.size() - pending.size();
  StopSignals signals;
  const TableBuildOutcome done = runPendingTableRuns(o, ctx, f, runs, pending, reused, *db, built);
  const std::size_t stored = reused + static_cast<std::size_t>(done.ran);
  if (stopSignal() != 0 && stored < runs.size())
    throw stoppedBuild(stored, runs.size(), done.stopped);
  const int ran = done.ran, resumed = done.resumed;
  const json table = assembleTable(o.name, f, runs, built.results, built.ids, built.walls);
  const std::int64_t id = storeTable(*db, table);
  json out = {{"table_id", "table:" + std::to_string(id)},
              {"name", o.name},
              {"runs", runs.size()},
              {"ran", ran},
              {"reused", reused},
              {"resumed_from_checkpoint", resumed},
              {"jobs", o.jobs},
              {"workers", done.workers},
              {"threads_per_worker", done.threads_per_worker},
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

void addTableGridOptions(CLI::App* build, TablesCommandOptions* o) {
  build->add_option("NAME", o->name, "The table's name")->required();
  build->add_option("--family", o->family, "Recipe whose fresh density the family takes")
      ->capture_default_str();
  auto* rho = build->add_option("--density-kg-m3", o->density_kg_m3, "The family's density (kg/m3)")
                  ->check(checks::positive("kg/m3", core::PhysicalLimits::max_density_kg_m3));
  build
      ->add_option("--densities", o->densities,
                   "Densities in kg/m3, A:B:STEP or D1,D2,...: one family per density and "
                   "yield stress (instead of --family, --density-kg-m3)")
      ->excludes(rho);
  build->add_option("--yield-stress-pa", o->yield_stress_pa,
                    "Yield stress in Pa, or several (A:B:STEP or T1,T2,...; default: the "
                    "scenes')");
  build->add_option("--viscosities", o->viscosities, "A:B:STEP or V1,V2,... in Pa s")
      ->capture_default_str();
  build->add_option("--tests", o->tests, "slump, lbox or slump,lbox")->capture_default_str();
  build->add_option("--bars", o->bars, "L-box bars (2 or 3)")
      ->check(CLI::IsMember({2, 3}))
      ->capture_default_str();
  auto* np =
      build->add_option("--particles", o->particles, "Particles per run (default: the scenes')")
          ->check(checks::integerRange(200, 5000000));
  build
      ->add_option("--spacing-mm", o->spacing_mm, "Particle spacing in mm (instead of --particles)")
      ->check(checks::positive("mm"))
      ->excludes(np);
  build
      ->add_option("--until", o->until_s,
                   "Every run to this simulated time in s (default: to its end criterion)")
      ->check(checks::positive("s"));
  build
      ->add_option("--checkpoint-every", o->checkpoint_every_s,
                   "Simulated s between the checkpoints of a run (DB.tables/KEY/)")
      ->check(checks::positive("s"))
      ->capture_default_str();
}

void setupTablesCommand(CLI::App& parent, AppContext& ctx) {
  auto* tables = parent.add_subcommand(
      "tables", "Correlation tables built by the engine: build, list, show, export, delete");
  tables->require_subcommand(1);
  auto o = std::make_shared<TablesCommandOptions>();
  auto* build = tables->add_subcommand(
      "build", "Run the engine over a grid of plastic viscosities and store the table");
  addTableGridOptions(build, o.get());
  build
      ->add_option("--jobs", o->jobs,
                   "Runs at once, each with its share of the OpenMP threads (omp_get_max_threads() "
                   "/ N, at least 1)")
      ->check(checks::integerRange(1, kMaxTableJobs))
      ->capture_default_str();
  build->add_flag("--json", o->json, "JSON output");
  build->callback([o, &ctx] { runTablesBuild(*o, ctx); });
  setupTablesPlanCommands(*tables, ctx);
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

// `sccmix tables build`: a coarse table of the engine, built whole; built again (a no-op);
// and built with its first run killed by SIGKILL after its first checkpoint, then built
// again: the killed run goes on from its checkpoint and the table is the same, to the bit.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "CliRunner.h"
#include "TableBuild.h"
#include "TablesCommand.h"
#include "core/Errors.h"

namespace fs = std::filesystem;
using nlohmann::json;
using sccmix_test::runShell;
using sccmix_test::shellQuote;
using sccmix_test::tempDir;

namespace {

const char* const kBuild =
    "$SCCMIX tables build tiny --tests slump --viscosities 6,8 --particles 2000 --until 2.8 -q "
    "--checkpoint-every 0.2 --json";

std::string fresh(const std::string& name) {
  const std::string d = tempDir() + "/" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(TablesBuild, ViscosityGrids) {
  using sccmix::app::parseViscosityGrid;
  EXPECT_EQ(parseViscosityGrid("6:14:2"), (std::vector<double>{6, 8, 10, 12, 14}));
  EXPECT_EQ(parseViscosityGrid("6,8,10"), (std::vector<double>{6, 8, 10}));
  EXPECT_THROW(parseViscosityGrid("8,6"), sccmix::core::UsageError);
  EXPECT_THROW(parseViscosityGrid("6"), sccmix::core::UsageError);
  EXPECT_THROW(parseViscosityGrid("6:nan:2"), sccmix::core::UsageError);
  EXPECT_THROW(parseViscosityGrid("6:14"), sccmix::core::UsageError);
}

TEST(TablesBuild, AKilledBuildGoesOnInsideItsRunAndEndsWithTheSameTable) {
  const std::string dir = fresh("tables");
  const CliResult whole = runShell(kBuild, dir + "/whole.db");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const json w = json::parse(whole.out);
  EXPECT_EQ(w["ran"], 2);
  ASSERT_EQ(w["table"]["t500_s"].size(), 2u);

  // built again: every run is stored, nothing runs
  const CliResult again = runShell(kBuild, dir + "/whole.db");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(json::parse(again.out)["ran"], 0);
  EXPECT_EQ(json::parse(again.out)["table"]["t500_s"], w["table"]["t500_s"]);

  // killed in its first run, after that run's first checkpoint
  const std::string db = dir + "/killed.db";
  const std::string ck = shellQuote(db + ".tables");
  const CliResult killed = runShell(
      std::string(kBuild) + " > /dev/null & pid=$!; while [ -z \"$(find " + ck +
          " -name checkpoint.sccmix 2>/dev/null)\" ] && kill -0 $pid 2>/dev/null; do sleep 0.02; "
          "done; sleep 0.3; kill -KILL $pid; wait $pid",
      db);
  ASSERT_EQ(killed.exit_code, 137) << "the build ended before the kill: " << killed.err;
  const CliResult resumed = runShell(kBuild, db);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const json r = json::parse(resumed.out);
  EXPECT_EQ(r["resumed_from_checkpoint"], 1) << resumed.out;
  EXPECT_EQ(r["table"]["t500_s"], w["table"]["t500_s"]) << "the resumed build's table differs";
  EXPECT_FALSE(fs::exists(db + ".tables") && !fs::is_empty(db + ".tables"))
      << "a stored run's checkpoint was left";
}

// `tables plan|run|merge`: the tasks of a plan run one by one into their own databases and
// merged give the serial build's table, to the bit; a missing task and a plan of another
// engine are refused (exit 3).
TEST(TablesPlan, TasksRunOneByOneAndMergedGiveTheSerialBuildsTable) {
  const std::string dir = fresh("tables-plan");
  const std::string grid = " --tests slump --viscosities 6,8 --particles 2000 --until 2.8 -q";
  const CliResult serial =
      runShell("$SCCMIX tables build tiny" + grid + " --json", dir + "/serial.db");
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  const std::string plan = shellQuote(dir + "/plan.json");
  const CliResult planned =
      runShell("$SCCMIX tables plan tiny" + grid + " --out " + plan, dir + "/project.db");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  for (int k = 0; k < 2; ++k) {
    const CliResult task =
        runShell("$SCCMIX tables run " + plan + " -q --task " + std::to_string(k),
                 dir + "/run-" + std::to_string(k) + ".db");
    ASSERT_EQ(task.exit_code, 0) << task.err;
    EXPECT_TRUE(json::parse(task.out)["ran"].get<bool>());
  }
  const std::string runs = shellQuote(dir + "/run-0.db") + " " + shellQuote(dir + "/run-1.db");
  const CliResult partial =
      runShell("$SCCMIX tables merge tiny " + shellQuote(dir + "/run-0.db"), dir + "/partial.db");
  EXPECT_EQ(partial.exit_code, 3) << partial.err;
  EXPECT_NE(partial.err.find("tasks 1 of 2"), std::string::npos) << partial.err;

  const CliResult merged = runShell("$SCCMIX tables merge tiny " + runs, dir + "/project.db");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  const CliResult shown = runShell("$SCCMIX tables show tiny", dir + "/project.db");
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  const json m = json::parse(shown.out), s = json::parse(serial.out)["table"];
  for (const char* column : {"plastic_viscosity_pa_s", "t500_s", "density_kg_m3"})
    EXPECT_EQ(m[column], s[column]) << column;
  // the merged runs are the project's: a build of the same grid there runs nothing
  const CliResult rebuilt =
      runShell("$SCCMIX tables build tiny" + grid + " --json", dir + "/project.db");
  ASSERT_EQ(rebuilt.exit_code, 0) << rebuilt.err;
  EXPECT_EQ(json::parse(rebuilt.out)["ran"], 0);

  // a plan whose keys this sccmix does not compute (another engine version or defaults)
  const CliResult forged = runShell("sed -i 's/\"key\": \"[0-9a-f]*\"/\"key\": \"0\"/' " + plan +
                                        " && $SCCMIX tables run " + plan + " --task 0",
                                    dir + "/forged.db");
  EXPECT_EQ(forged.exit_code, 3) << forged.err;
  EXPECT_NE(forged.err.find("another engine version"), std::string::npos) << forged.err;
}

// A grid of families: every density with every yield stress, a row each per viscosity, the
// density and yield stress as arrays of one value per row; one family keeps them as numbers.
TEST(TablesGrid, RowsOfSeveralFamiliesCarryTheirDensityAndYieldStress) {
  sccmix::app::TableFamily f;
  f.densities_kg_m3 = {2300, 2500};
  f.yield_stresses_pa = {12};
  std::vector<sccmix::app::TableRun> runs;
  std::vector<json> results;
  for (const char* scene : {"slump", "lbox"})
    for (double rho : f.densities_kg_m3)
      for (double eta : {8.0, 12.0}) {
        runs.push_back({scene, rho, 12.0, eta, json::object(), "k"});
        // a made-up time that tells the row: density / 1000 + viscosity / 100
        const double t = rho / 1000 + eta / 100;
        results.push_back(std::string(scene) == "slump"
                              ? json{{"t500_s", t}, {"steps", 7}}
                              : json{{"lbox_t200_s", t}, {"lbox_t400_s", 2 * t}});
      }
  const std::vector<std::int64_t> ids(runs.size(), 1);
  const std::vector<double> walls(runs.size(), 0.0);
  const json t = sccmix::app::assembleTable("grid", f, runs, results, ids, walls);
  EXPECT_EQ(t["density_kg_m3"], json({2300.0, 2300.0, 2500.0, 2500.0}));
  EXPECT_EQ(t["yield_stress_pa"], json({12.0, 12.0, 12.0, 12.0}));
  EXPECT_EQ(t["plastic_viscosity_pa_s"], json({8.0, 12.0, 8.0, 12.0}));
  ASSERT_EQ(t["t500_s"].size(), 4u);
  ASSERT_EQ(t["lbox_t400_s"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const double expected = t["density_kg_m3"][i].get<double>() / 1000 +
                            t["plastic_viscosity_pa_s"][i].get<double>() / 100;
    EXPECT_EQ(t["t500_s"][i], expected) << i;
    EXPECT_EQ(t["lbox_t400_s"][i], 2 * expected) << i;
  }
  EXPECT_FALSE(t.contains("steps"));

  f.densities_kg_m3 = {2300};
  runs.resize(2);
  results.resize(2);
  const json one = sccmix::app::assembleTable("one", f, runs, results, {1, 1}, {0.0, 0.0});
  EXPECT_EQ(one["density_kg_m3"], 2300.0);
  EXPECT_EQ(one["yield_stress_pa"], 12.0);
  EXPECT_EQ(one["plastic_viscosity_pa_s"], json({8.0, 12.0}));
}

// The grid's flags through the plan (no run): densities by yield stresses by viscosities,
// spacing instead of particles in the keys, and bad values refused naming the flag.
TEST(TablesGrid, PlanOfAGridAndItsBadValues) {
  const std::string dir = fresh("tables-grid");
  const std::string plan = shellQuote(dir + "/plan.json");
  const CliResult r = runShell(
      "$SCCMIX tables plan g --densities 2300:2500:100 --yield-stress-pa 5,20 --viscosities 8,12 "
      "--tests slump --spacing-mm 12 --out " +
          plan + " && cat " + plan,
      dir + "/p.db");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json p = json::parse(r.out.substr(r.out.find('{')));
  ASSERT_EQ(p["tasks"].size(), 12u);  // 3 densities x 2 yield stresses x 2 viscosities
  EXPECT_EQ(p["options"]["densities_kg_m3"], "2300,2400,2500");
  EXPECT_EQ(p["options"]["spacing_mm"], 12.0);
  for (const auto& [args, flag] : std::vector<std::pair<std::string, std::string>>{
           {"--densities 2300,nan", "--densities"},
           {"--densities 2400,2300", "--densities"},
           {"--yield-stress-pa -1", "--yield-stress-pa"},
           {"--yield-stress-pa 5:1e9:5", "--yield-stress-pa"},
           {"--densities 2300 --density-kg-m3 2400", "--densities"},
           {"--particles 2000 --spacing-mm 10", "--spacing-mm"}}) {
    const CliResult bad =
        runShell("$SCCMIX tables plan g " + args + " --out " + plan, dir + "/p.db");
    EXPECT_EQ(bad.exit_code, 2) << args << ": " << bad.err;
    EXPECT_NE(bad.err.find(flag), std::string::npos) << args << ": " << bad.err;
  }
}

// `sccmix tables build`: a coarse table of the engine, built whole; built again (a no-op);
// and built with its first run killed by SIGKILL after its first checkpoint, then built
// again: the killed run goes on from its checkpoint and the table is the same, to the bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>

#include "CliRunner.h"
#include "TableBuild.h"
#include "TableBuildJobs.h"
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
  const std::string grid = " --tests slump --viscosities 6,8 --particles 2000 -q";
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

// `tables build --jobs N`: each worker's OpenMP teams have its share of the threads (set in
// the worker's own thread: a new thread starts from the process's initial thread count, not
// from the caller's), the workers run at once, and a worker's error reaches the caller.
TEST(TablesJobs, EachWorkerRunsTeamsOfItsShareOfTheThreads) {
  const int before = omp_get_max_threads();
  // two splits: a worker that kept the initial count would match at most one of them
  for (const auto& [total, workers] : std::vector<std::pair<int, int>>{{8, 2}, {9, 3}, {3, 4}}) {
    omp_set_num_threads(total);
    EXPECT_EQ(sccmix::app::threadsPerWorker(workers), std::max(1, total / workers));
    std::vector<int> team(static_cast<std::size_t>(workers), 0);
    std::atomic<int> arrived{0};
    std::atomic<bool> together{true};
    sccmix::app::runOnWorkers(workers, [&](int w) {
      int size = 0;
#pragma omp parallel
      {
#pragma omp single
        size = omp_get_num_threads();
      }
      team[static_cast<std::size_t>(w)] = size;
      // every worker waits for the others: run one after another, they never all arrive
      ++arrived;
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (arrived.load() < workers && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      if (arrived.load() < workers) together = false;
    });
    for (int w = 0; w < workers; ++w)
      EXPECT_EQ(team[static_cast<std::size_t>(w)], std::max(1, total / workers))
          << total << " threads, " << workers << " workers, worker " << w;
    EXPECT_TRUE(together) << workers << " workers did not run at once";
    EXPECT_EQ(omp_get_max_threads(), total) << "the caller's thread count changed";
  }
  EXPECT_THROW(sccmix::app::runOnWorkers(3,
                                         [](int w) {
                                           if (w == 1) throw std::runtime_error("worker 1 failed");
                                         }),
               std::runtime_error);
  omp_set_num_threads(before);
}

namespace {

/// The exported table without what differs from build to build of the same runs: each run's
/// wall time, and its id (the order in which runs are stored). Its key stays.
std::string tableOfTheRuns(const std::string& db) {
  const CliResult shown = runShell("$SCCMIX tables export jobs", db);
  EXPECT_EQ(shown.exit_code, 0) << shown.err;
  json t = json::parse(shown.out, nullptr, false);
  if (!t.is_object()) return "not a table: " + shown.out;
  for (json& run : t["provenance"]["runs"]) {
    run.erase("wall_time_s");
    run.erase("run_id");
  }
  return t.dump(2);
}

std::size_t storedRuns(const std::string& db) {
  const CliResult listed = runShell("$SCCMIX db list runs --json", db);
  EXPECT_EQ(listed.exit_code, 0) << listed.err;
  const json l = json::parse(listed.out, nullptr, false);
  return l.is_object() && l["runs"].is_array() ? l["runs"].size() : 0;
}

}  // namespace

// Two jobs give the one job's table (every column and the runs' keys and inputs, to the bit);
// a build stopped by SIGINT while its workers run keeps its finished runs, and the build run
// again with two jobs reruns none of them and ends with the same table.
TEST(TablesJobs, TwoJobsGiveOneJobsTableAndAStoppedBuildRerunsNothingStored) {
  const std::string dir = fresh("tables-jobs");
  const std::string grid =
      " --tests slump --viscosities 5,6,7 --particles 2000 --until 1.8 --checkpoint-every 0.2";
  const CliResult one = runShell("$SCCMIX tables build jobs" + grid + " -q --json", dir + "/1.db");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const json t = json::parse(one.out);
  EXPECT_EQ(t["ran"], 3);
  EXPECT_EQ(t["workers"], 1);
  const std::string reference = tableOfTheRuns(dir + "/1.db");
  ASSERT_EQ(t["table"]["t500_s"].size(), 3u);

  // stopped once a first run is stored: two workers ran runs 1 and 2, one of them then took
  // run 3, which the signal stops
  const std::string db = dir + "/stopped.db", log = shellQuote(dir + "/stopped.err");
  const CliResult stopped =
      runShell("$SCCMIX tables build jobs" + grid + " --jobs 2 > /dev/null 2> " + log +
                   " & pid=$!; while ! grep -q 'stored as run:' " + log +
                   " 2>/dev/null && kill -0 $pid 2>/dev/null; do sleep 0.02; done; kill -INT $pid; "
                   "wait $pid; status=$?; cat " +
                   log + " >&2; exit $status",
               db);
  ASSERT_EQ(stopped.exit_code, 130) << "the build ended before the signal: " << stopped.err;
  const std::size_t kept = storedRuns(db);
  EXPECT_GE(kept, 1u);
  EXPECT_LT(kept, 3u);
  EXPECT_NE(stopped.err.find(std::to_string(kept) + " of 3 runs are stored"), std::string::npos)
      << stopped.err;
  const CliResult resumed =
      runShell("$SCCMIX tables build jobs" + grid + " -q --json --jobs 2", db);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const json r = json::parse(resumed.out);
  EXPECT_EQ(r["reused"], kept);
  EXPECT_EQ(r["ran"], 3 - kept);
  EXPECT_EQ(r["workers"], std::min<std::size_t>(2, 3 - kept));
  EXPECT_EQ(storedRuns(db), 3u) << "a stored run was run again";
  EXPECT_EQ(tableOfTheRuns(db), reference);
}

TEST(TablesJobs, BadJobsValuesExitTwoNamingTheFlag) {
  const std::string dir = fresh("tables-jobs-bad");
  for (const char* bad : {"0", "65", "-1", "abc", "2.5", "nan"}) {
    const CliResult r = runShell(std::string("$SCCMIX tables build bad --tests slump --jobs ") +
                                     bad + " --viscosities 6,8 --particles 2000 --until 0.1",
                                 dir + "/bad.db");
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--jobs"), std::string::npos) << bad << ": " << r.err;
    EXPECT_NE(r.err.find(bad), std::string::npos) << bad << ": " << r.err;
  }
  const CliResult range = runShell("$SCCMIX tables build bad --jobs 65", dir + "/bad.db");
  EXPECT_NE(range.err.find("[1, 64]"), std::string::npos) << range.err;
}

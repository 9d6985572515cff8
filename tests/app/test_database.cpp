// The project database: schema and migrations, WAL, transactions (commit,
// rollback on exception, nesting), records round trip, and a writer killed
// mid-transaction (SIGKILL and _exit) leaves all or none of its batch.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "CliRunner.h"
#include "Database.h"

namespace fs = std::filesystem;
using sccmix::app::Database;

namespace {

std::string freshDbPath(const std::string& name) {
  const std::string p = sccmix_test::tempDir() + "/" + name + ".db";
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p + suffix);
  return p;
}

sccmix::app::RecipeRecord sampleRecipe(const std::string& name) {
  sccmix::app::RecipeRecord r;
  r.name = name;
  r.source = "test";
  r.json = R"({"schema":"sccmix.recipe/1","id":")" + name +
           R"(","kg_per_m3":{"cement":500,"water":180}})";
  return r;
}

/// Context of a project on `dataDir` with a fresh database `name`.db.
sccmix::app::AppContext projectContext(const std::string& dataDir, const std::string& name) {
  sccmix::app::GlobalOptions g;
  g.data_dir = dataDir;
  g.db_path = freshDbPath(name);
  return sccmix::app::AppContext(g);
}

std::int64_t countRows(Database& db, const std::string& table, const std::string& where = "1") {
  auto s = db.prepare("SELECT count(*) FROM " + table + " WHERE " + where);
  return s.step() ? s.columnInt(0) : -1;
}

}  // namespace

TEST(Database, CreatesLatestSchemaInWalMode) {
  const std::string path = freshDbPath("schema");
  Database db(path);
  EXPECT_EQ(db.schemaVersion(), Database::latestSchemaVersion());
  EXPECT_GE(Database::latestSchemaVersion(), 2);
  EXPECT_EQ(db.journalMode(), "wal");
  EXPECT_EQ(db.integrityCheck(), "ok");
  auto fk = db.prepare("PRAGMA foreign_keys");
  ASSERT_TRUE(fk.step());
  EXPECT_EQ(fk.columnInt(0), 1);
  for (const char* t : {"materials", "recipes", "designs", "design_mixes", "simulation_runs",
                        "correlation_tables", "settings"})
    EXPECT_EQ(countRows(db, "sqlite_master", std::string("type='table' AND name='") + t + "'"), 1)
        << t;
}

TEST(Database, MigratesAnOlderSchemaInOrder) {
  const std::string path = freshDbPath("migrate");
  {
    // A version-1 database: only the first migration's tables.
    Database db(path);
    db.exec(
        "DROP TABLE design_mixes; DROP TABLE settings; DROP INDEX simulation_runs_recipe; "
        "PRAGMA user_version = 1");
    ASSERT_EQ(db.schemaVersion(), 1);
    db.addRecipe(sampleRecipe("old"));
  }
  Database db(path);
  EXPECT_EQ(db.schemaVersion(), Database::latestSchemaVersion());
  EXPECT_EQ(countRows(db, "sqlite_master", "type='table' AND name='design_mixes'"), 1);
  EXPECT_EQ(db.listRecipes().size(), 1u);  // data kept
}

TEST(Database, AVersionTwoDatabasesSeededDefaultTableGivesWayToTheShippedSource) {
  const std::string path = freshDbPath("seeded-default");
  {
    // a version-2 database as the seeding of older sccmix left it
    Database db(path);
    db.exec(
        "INSERT INTO settings(key, value) VALUES ('default_correlation_table', 'thesis_mix4'); "
        "PRAGMA user_version = 2");
  }
  Database db(path);
  EXPECT_EQ(db.schemaVersion(), Database::latestSchemaVersion());
  EXPECT_FALSE(db.setting("default_correlation_table").has_value());
  EXPECT_EQ(db.setting("default_correlation_table_when_seeded").value_or(""), "thesis_mix4");
  // a default the user chose is kept
  const std::string other = freshDbPath("user-default");
  {
    Database d(other);
    d.exec(
        "INSERT INTO settings(key, value) VALUES ('default_correlation_table', 'mine'); "
        "PRAGMA user_version = 2");
  }
  Database d(other);
  EXPECT_EQ(d.setting("default_correlation_table").value_or(""), "mine");
}

TEST(Database, RefusesANewerSchema) {
  const std::string path = freshDbPath("newer");
  {
    Database db(path);
    db.exec("PRAGMA user_version = 999");
  }
  try {
    Database db(path);
    FAIL() << "opened a newer schema";
  } catch (const sccmix::app::DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open database " + path), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("999"), std::string::npos) << e.what();
  }
}

TEST(Database, OpenErrorNamesThePath) {
  try {
    Database db("/nonexistent-dir/x.db");
    FAIL();
  } catch (const sccmix::core::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open database /nonexistent-dir/x.db"),
              std::string::npos)
        << e.what();
  }
}

TEST(Database, NotADatabaseIsAFileError) {
  const std::string path = freshDbPath("garbage");
  {
    std::ofstream out(path);
    out << "this is not an SQLite database, just text long enough to have a "
           "header................\n";
  }
  EXPECT_THROW(Database db(path), sccmix::app::DatabaseError);
}

TEST(Database, TransactionRollsBackOnException) {
  Database db(freshDbPath("rollback"));
  try {
    db.transaction([&] {
      db.addRecipe(sampleRecipe("a"));
      db.addRecipe(sampleRecipe("b"));
      throw std::runtime_error("boom");
    });
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(db.listRecipes().size(), 0u);
  {
    Database::Transaction tx(db);
    db.addRecipe(sampleRecipe("c"));
    // no commit: destructor rolls back
  }
  EXPECT_EQ(db.listRecipes().size(), 0u);
  db.transaction([&] { db.addRecipe(sampleRecipe("d")); });
  ASSERT_EQ(db.listRecipes().size(), 1u);
  EXPECT_EQ(db.listRecipes()[0].name, "d");
}

TEST(Database, NestedTransactionRollsBackOnlyItsPart) {
  Database db(freshDbPath("nested"));
  {
    Database::Transaction outer(db);
    db.addRecipe(sampleRecipe("kept"));
    try {
      Database::Transaction inner(db);
      db.addRecipe(sampleRecipe("dropped"));
      throw std::runtime_error("inner fails");
    } catch (const std::runtime_error&) {
    }
    outer.commit();
  }
  const auto all = db.listRecipes();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].name, "kept");
}

TEST(Database, InvalidJsonIsRejectedAndNothingWritten) {
  Database db(freshDbPath("badjson"));
  sccmix::app::RecipeRecord bad = sampleRecipe("bad");
  bad.json = "{not json";
  EXPECT_THROW(db.addRecipe(bad), sccmix::app::DatabaseError);
  EXPECT_EQ(db.listRecipes().size(), 0u);
}

TEST(Database, RecordsRoundTrip) {
  Database db(freshDbPath("records"));
  const auto rid = db.addRecipe(sampleRecipe("mixA"));
  const auto r = db.recipe(rid);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->name, "mixA");
  EXPECT_EQ(r->source, "test");
  EXPECT_EQ(nlohmann::json::parse(r->json)["kg_per_m3"]["cement"], 500);
  EXPECT_FALSE(r->created_utc.empty());
  EXPECT_FALSE(db.recipe(rid + 100));

  sccmix::app::DesignRecord d;
  d.grade = "60";
  d.objective = "closest";
  d.inputs_json = R"({"grade":"60","count":2})";
  d.results_json = R"({"mixes":[]})";
  sccmix::app::RecipeRecord m1 = sampleRecipe("m1"), m2 = sampleRecipe("m2");
  m1.source.clear();  // filled with the design id
  const auto did = db.addDesign(d, {m1, m2});
  const auto dd = db.design(did);
  ASSERT_TRUE(dd);
  EXPECT_EQ(dd->grade, "60");
  ASSERT_EQ(dd->recipe_ids.size(), 2u);
  EXPECT_EQ(db.recipe(dd->recipe_ids[1])->name, "m2");
  EXPECT_EQ(db.recipe(dd->recipe_ids[0])->source, "design:" + std::to_string(did));
  EXPECT_EQ(db.recipe(dd->recipe_ids[1])->source, "test");

  sccmix::app::SimulationRunRecord run;
  run.scene = "slump";
  run.recipe_id = rid;
  run.recipe_json = r->json;
  run.parameters_json = R"({"particles":1000})";
  run.results_json = R"({"t500_s":2.1})";
  run.wall_time_s = 12.5;
  const auto runid = db.storeSimulationRun(run);
  const auto rr = db.simulationRun(runid);
  ASSERT_TRUE(rr);
  EXPECT_EQ(rr->scene, "slump");
  ASSERT_TRUE(rr->recipe_id);
  EXPECT_EQ(*rr->recipe_id, rid);
  EXPECT_DOUBLE_EQ(rr->wall_time_s, 12.5);
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(rr->results_json)["t500_s"].get<double>(), 2.1);

  // A run naming a recipe that does not exist breaks the foreign key.
  run.recipe_id = 98765;
  EXPECT_THROW(db.storeSimulationRun(run), sccmix::app::DatabaseError);
  EXPECT_EQ(db.listSimulationRuns().size(), 1u);

  sccmix::app::CorrelationTableRecord t{0, "tab", "test", R"({"plastic_viscosity_pa_s":[1,2]})",
                                        ""};
  db.upsertCorrelationTable(t);
  t.source = "test2";
  db.upsertCorrelationTable(t);
  EXPECT_EQ(db.listCorrelationTables().size(), 1u);
  EXPECT_EQ(db.correlationTable(std::string("tab"))->source, "test2");
  db.seedCorrelationTable({0, "tab", "seed", "{}", ""});  // exists: ignored
  EXPECT_EQ(db.correlationTable(std::string("tab"))->source, "test2");
  EXPECT_THROW(db.setDefaultCorrelationTable("nope"), sccmix::app::DatabaseError);
  db.setDefaultCorrelationTable("tab");
  EXPECT_EQ(db.defaultCorrelationTable()->name, "tab");

  const auto c = db.counts();
  EXPECT_EQ(c.recipes, 3);
  EXPECT_EQ(c.designs, 1);
  EXPECT_EQ(c.runs, 1);
  EXPECT_EQ(c.tables, 1);
}

TEST(Database, ProjectDatabaseIsSeededWithThesisMix4Table) {
  const sccmix::app::AppContext ctx = projectContext(SCCMIX_DATA_DIR, "project");
  {
    auto db = sccmix::app::openProjectDatabase(ctx);
    const auto t = db->defaultCorrelationTable();
    ASSERT_TRUE(t);
    EXPECT_EQ(t->name, "thesis_mix4");
    const auto j = nlohmann::json::parse(t->json);
    EXPECT_EQ(j["t500_s"].size(), j["plastic_viscosity_pa_s"].size());
    EXPECT_GT(db->listMaterials().size(), 5u);
  }
  auto db = sccmix::app::openProjectDatabase(ctx);  // second open: not seeded twice
  EXPECT_EQ(db->listCorrelationTables().size(), 1u);
}

// --------------------------------------------------------- kill mid-write

namespace {

constexpr int kBatch = 2000;

/// In a child process: opens the db, starts one transaction that writes
/// kBatch recipes with large JSON (so pages spill to the WAL before the
/// commit), tells the parent after half of them, then either waits to be
/// SIGKILLed or _exits without committing.
void childWriter(const std::string& path, int notify_fd, bool self_exit, bool commit) {
  try {
    Database db(path);
    Database::Transaction tx(db);
    const std::string pad(2000, 'x');
    for (int i = 0; i < kBatch; ++i) {
      sccmix::app::RecipeRecord r = sampleRecipe("batch" + std::to_string(i));
      r.source = pad;
      db.addRecipe(r);
      if (i == kBatch / 2) {
        const char c = 'h';
        if (::write(notify_fd, &c, 1) != 1) ::_exit(3);
        if (self_exit) ::_exit(0);  // killed mid-write, no rollback, no close
        if (!commit) ::pause();     // wait for SIGKILL
      }
    }
    tx.commit();
    const char c = 'c';
    if (::write(notify_fd, &c, 1) != 1) ::_exit(3);
    ::_exit(0);  // committed, then vanish without closing
  } catch (...) {
    ::_exit(2);
  }
}

struct KillOutcome {
  std::int64_t batch_rows = -1;
  std::int64_t prior_rows = -1;
  std::string integrity;
  std::uintmax_t wal_bytes_at_death = 0;  ///< uncommitted pages the writer had spilled
};

KillOutcome runKillScenario(const std::string& name, bool self_exit, bool commit) {
  const std::string path = freshDbPath(name);
  {
    Database db(path);
    db.addRecipe(sampleRecipe("before"));  // committed before the child starts
  }
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    childWriter(path, fds[1], self_exit, commit);
  }
  ::close(fds[1]);
  char c = 0;
  EXPECT_EQ(::read(fds[0], &c, 1), 1);
  EXPECT_EQ(c, 'h');
  if (!self_exit && !commit) {
    EXPECT_EQ(::kill(pid, SIGKILL), 0);
  }
  if (commit) {
    EXPECT_EQ(::read(fds[0], &c, 1), 1);
    EXPECT_EQ(c, 'c');
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(fds[0]);
  if (!self_exit && !commit) {
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  } else {
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  }
  KillOutcome o;
  std::error_code ec;
  o.wal_bytes_at_death = fs::file_size(path + "-wal", ec);
  Database db(path);
  o.integrity = db.integrityCheck();
  o.batch_rows = countRows(db, "recipes", "name LIKE 'batch%'");
  o.prior_rows = countRows(db, "recipes", "name = 'before'");
  return o;
}

}  // namespace

TEST(DatabaseCrash, SigkillMidTransactionLeavesNoneOfTheBatch) {
  const KillOutcome o = runKillScenario("kill9", /*self_exit=*/false, /*commit=*/false);
  // The writer had already put pages of its open transaction into the WAL:
  // recovery has something to discard.
  EXPECT_GT(o.wal_bytes_at_death, 0u);
  std::cout << "[ info ] WAL at SIGKILL: " << o.wal_bytes_at_death << " bytes\n";
  EXPECT_EQ(o.integrity, "ok");
  EXPECT_EQ(o.batch_rows, 0);
  EXPECT_EQ(o.prior_rows, 1);
}

TEST(DatabaseCrash, ExitMidTransactionLeavesNoneOfTheBatch) {
  const KillOutcome o = runKillScenario("exit_mid", /*self_exit=*/true, /*commit=*/false);
  EXPECT_EQ(o.integrity, "ok");
  EXPECT_EQ(o.batch_rows, 0);
  EXPECT_EQ(o.prior_rows, 1);
}

TEST(DatabaseCrash, ExitAfterCommitKeepsAllOfTheBatch) {
  const KillOutcome o = runKillScenario("exit_after", /*self_exit=*/false, /*commit=*/true);
  EXPECT_EQ(o.integrity, "ok");
  EXPECT_EQ(o.batch_rows, kBatch);
  EXPECT_EQ(o.prior_rows, 1);
}

TEST(DatabaseConcurrency, TwoWritersAtOnceLoseNothing) {
  // Two processes write at the same time, one transaction per row: the busy
  // timeout and BEGIN IMMEDIATE serialise them, nothing is lost.
  const std::string path = freshDbPath("two_writers");
  { Database db(path); }
  constexpr int kRows = 150;
  pid_t pids[2];
  for (int w = 0; w < 2; ++w) {
    pids[w] = ::fork();
    if (pids[w] == 0) {
      try {
        Database db(path);
        for (int i = 0; i < kRows; ++i)
          db.addRecipe(sampleRecipe("w" + std::to_string(w) + "_" + std::to_string(i)));
        ::_exit(0);
      } catch (...) {
        ::_exit(2);
      }
    }
  }
  for (pid_t pid : pids) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  }
  Database db(path);
  EXPECT_EQ(db.integrityCheck(), "ok");
  EXPECT_EQ(countRows(db, "recipes", "name LIKE 'w0_%'"), kRows);
  EXPECT_EQ(countRows(db, "recipes", "name LIKE 'w1_%'"), kRows);
}

TEST(Database, SeedsTheBuiltInTableWhenTheDataFileIsMissing) {
  // A data dir with only materials.json: the thesis table comes from core.
  const std::string dir = sccmix_test::tempDir() + "/data_no_tables";
  fs::create_directories(dir);
  fs::copy_file(std::string(SCCMIX_DATA_DIR) + "/materials.json", dir + "/materials.json",
                fs::copy_options::overwrite_existing);
  const sccmix::app::AppContext ctx = projectContext(dir, "builtin_table");
  auto db = sccmix::app::openProjectDatabase(ctx);
  const auto t = db->defaultCorrelationTable();
  ASSERT_TRUE(t);
  EXPECT_EQ(t->name, "thesis_mix4");
  const auto j = nlohmann::json::parse(t->json);
  ASSERT_EQ(j["t500_s"].size(), 5u);
  EXPECT_DOUBLE_EQ(j["t500_s"][2].get<double>(), 2.2);  // at 10 Pa s
}

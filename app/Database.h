#pragma once
// The sccmix project database (SQLite): materials, recipes (JSON v1 text),
// designs with their inputs and results, simulation runs and correlation
// tables. Default path: --db PATH, else $SCCMIX_DB, else ./sccmix.db
// (AppContext::dbPath).
//
// Guarantees:
//  * a versioned schema (PRAGMA user_version) brought up to date by ordered
//    migrations, each in its own transaction; a database written by a newer
//    sccmix is refused, never altered;
//  * WAL journal, foreign keys on, a busy timeout (other sccmix processes may
//    hold the database for a moment);
//  * every write runs in a transaction (Database::Transaction, RAII: rolled
//    back unless committed, e.g. when an exception leaves the scope), so a
//    process killed mid-write leaves either all or none of its batch
//    (tests/app/test_database.cpp kills a writer with SIGKILL to check).
//
// Errors are app::DatabaseError (a core::FileError: exit code 3) with context:
// "cannot open database x.db: unable to open database file".
#include <sqlite3.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "AppContext.h"
#include "core/Errors.h"

namespace sccmix::app {

class DatabaseError : public core::FileError {
 public:
  using core::FileError::FileError;
};

/// One prepared statement (RAII). Binding indices start at 1, columns at 0.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& db_path);
  Statement(Statement&&) noexcept;
  Statement& operator=(Statement&&) = delete;
  Statement(const Statement&) = delete;
  ~Statement();

  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);
  Statement& bind(int index, const std::string& value);
  Statement& bind(int index, const char* value) { return bind(index, std::string(value)); }
  Statement& bindNull(int index);
  Statement& bind(int index, const std::optional<std::int64_t>& value);
  Statement& bind(int index, const std::optional<double>& value);

  /// Steps once: true when a row is available, false when done.
  bool step();
  /// Steps to completion (for statements that return no rows).
  void run();
  void reset();

  std::int64_t columnInt(int col) const;
  double columnDouble(int col) const;
  std::string columnText(int col) const;
  bool columnIsNull(int col) const;

 private:
  [[noreturn]] void fail(const std::string& what, int rc) const;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
  std::string sql_;
  std::string dbPath_;
};

struct MaterialRecord {
  std::int64_t id = 0;
  std::string name;
  std::string kind;
  double density_kg_m3 = 0;
  std::string json;  ///< the material's entry of materials.json
};

struct RecipeRecord {
  std::int64_t id = 0;
  std::string name;
  std::string source;       ///< where it came from: a file, "design:2", "proportion"
  std::string created_utc;  ///< ISO 8601, filled by the database
  std::string json;         ///< recipe JSON v1 text (schema sccmix.recipe/1)
};

struct DesignRecord {
  std::int64_t id = 0;
  std::string grade;         ///< e.g. "60"
  std::string objective;     ///< closest | min-cement | min-cost | min-co2 | proportion
  std::string inputs_json;   ///< the request (flags, targets)
  std::string results_json;  ///< the output (mixes ...)
  std::string created_utc;
  std::vector<std::int64_t> recipe_ids;  ///< the mixes, stored as recipes, in rank order
};

/// A simulation run, as the SPH engine reports it.
struct SimulationRunRecord {
  std::int64_t id = 0;
  std::string scene;                      ///< e.g. "slump", "lbox", "jring"
  std::optional<std::int64_t> recipe_id;  ///< a recipe of this database, if any
  std::string recipe_json;                ///< the recipe simulated (JSON v1 text)
  std::string parameters_json;            ///< particles, spacing, tau_y, friction, seed ...
  std::string results_json;               ///< t500_s, spread_mm, stopped ...
  double wall_time_s = 0;
  std::string created_utc;
};

/// A flow-time correlation table (plastic viscosity -> t500, t200, ...).
struct CorrelationTableRecord {
  std::int64_t id = 0;
  std::string name;    ///< unique, e.g. "thesis_mix4"
  std::string source;  ///< who made it: "thesis", "run:5", a file
  std::string json;    ///< the table (data/tables/*.json format)
  std::string created_utc;
};

/// Counts of rows per table, for `db list` summaries and tests.
struct DatabaseCounts {
  std::int64_t materials = 0, recipes = 0, designs = 0, runs = 0, tables = 0;
};

class Database {
 public:
  enum class Access {
    ReadWrite,  ///< created if needed, migrated to the latest schema
    ReadOnly,   ///< never written; must already have the latest schema
  };
  /// Opens (creating if needed) and migrates the database at `path`.
  /// ":memory:" gives a private in-memory database. A schema version outside
  /// 0..latestSchemaVersion() is refused before anything is written.
  explicit Database(const std::string& path, Access access = Access::ReadWrite);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  const std::string& path() const { return path_; }
  sqlite3* handle() const { return db_; }
  /// PRAGMA user_version of the open database.
  int schemaVersion() const;
  /// The schema version this sccmix writes.
  static int latestSchemaVersion();
  /// PRAGMA journal_mode ("wal" for a file database).
  std::string journalMode() const;
  /// PRAGMA integrity_check: "ok" when sound.
  std::string integrityCheck() const;

  /// RAII transaction: BEGIN IMMEDIATE at the outermost level, SAVEPOINTs
  /// inside; rolled back by the destructor unless commit() was called.
  class Transaction {
   public:
    explicit Transaction(Database& db);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit();

   private:
    Database& db_;
    int depth_;
    bool done_ = false;
  };
  /// Runs `f` in a transaction; commits when it returns, rolls back if it throws.
  void transaction(const std::function<void()>& f);

  Statement prepare(const std::string& sql) const;
  void exec(const std::string& sql) const;
  std::int64_t lastInsertId() const;

  // Materials
  std::int64_t upsertMaterial(const MaterialRecord& m);
  std::vector<MaterialRecord> listMaterials() const;

  // Recipes
  std::int64_t addRecipe(const RecipeRecord& r);
  std::optional<RecipeRecord> recipe(std::int64_t id) const;
  std::vector<RecipeRecord> listRecipes() const;

  // Designs (the mixes are stored as recipes too, linked in rank order)
  std::int64_t addDesign(const DesignRecord& d, const std::vector<RecipeRecord>& mixes);
  std::optional<DesignRecord> design(std::int64_t id) const;
  std::vector<DesignRecord> listDesigns() const;

  // Simulation runs: what the SPH engine reports. Returns the run id.
  std::int64_t storeSimulationRun(const SimulationRunRecord& run);
  /// Replaces the stored run `id` (a checkpointed run stored when it starts, its results when
  /// it ends, or when it is resumed); false if there is no such run.
  bool updateSimulationRun(std::int64_t id, const SimulationRunRecord& run);
  std::optional<SimulationRunRecord> simulationRun(std::int64_t id) const;
  std::vector<SimulationRunRecord> listSimulationRuns() const;

  // Correlation tables
  /// Inserts or replaces the table of this name; returns its id.
  std::int64_t upsertCorrelationTable(const CorrelationTableRecord& t);
  /// Deletes the table `name`; false if there is none.
  bool deleteCorrelationTable(const std::string& name);
  /// Inserts the table only if no table of that name exists (seeding).
  void seedCorrelationTable(const CorrelationTableRecord& t);
  std::optional<CorrelationTableRecord> correlationTable(const std::string& name) const;
  std::optional<CorrelationTableRecord> correlationTable(std::int64_t id) const;
  std::vector<CorrelationTableRecord> listCorrelationTables() const;
  /// The table predictions use unless told otherwise (setting
  /// "default_correlation_table"; "thesis_mix4" when seeded).
  std::optional<CorrelationTableRecord> defaultCorrelationTable() const;
  void setDefaultCorrelationTable(const std::string& name);

  // Settings (key/value)
  std::optional<std::string> setting(const std::string& key) const;
  void setSetting(const std::string& key, const std::string& value);

  DatabaseCounts counts() const;

 private:
  void configure();
  void checkSchemaVersion(Access access) const;
  void migrate();
  std::string path_;
  sqlite3* db_ = nullptr;
  int txDepth_ = 0;
};

/// What a command does with the project database.
enum class DbUse {
  Write,  ///< stores something
  Read,   ///< only reads: an existing database that sccmix may not write
          ///< (a read-only file or directory) is opened read-only
};

/// Opens the project database of the context (AppContext::dbPath), and seeds
/// it on first use with the default correlation table
/// (data/tables/thesis_mix4.json) and the material library.
std::unique_ptr<Database> openProjectDatabase(const AppContext& ctx, DbUse use = DbUse::Write);

}  // namespace sccmix::app

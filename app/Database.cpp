#include "Database.h"

#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "JsonFile.h"
#include "core/Correlation.h"

namespace sccmix::app {

namespace {

std::string errorText(sqlite3* db, int rc) {
  std::string msg = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  if (msg.empty() || msg == "not an error") msg = sqlite3_errstr(rc);
  return msg;
}

/// The ordered schema migrations: entry i brings user_version i to i+1.
/// Never edit a released entry; append a new one.
const std::vector<std::string>& migrations() {
  static const std::vector<std::string> m = {
      // 1: recipes, designs and correlation tables
      R"sql(
CREATE TABLE materials (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  kind TEXT NOT NULL,
  density_kg_m3 REAL NOT NULL CHECK (density_kg_m3 > 0),
  json TEXT NOT NULL CHECK (json_valid(json))
);
CREATE TABLE recipes (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL,
  source TEXT NOT NULL DEFAULT '',
  created_utc TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ','now')),
  json TEXT NOT NULL CHECK (json_valid(json))
);
CREATE TABLE designs (
  id INTEGER PRIMARY KEY,
  grade TEXT NOT NULL,
  objective TEXT NOT NULL,
  inputs_json TEXT NOT NULL CHECK (json_valid(inputs_json)),
  results_json TEXT NOT NULL CHECK (json_valid(results_json)),
  created_utc TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ','now'))
);
CREATE TABLE simulation_runs (
  id INTEGER PRIMARY KEY,
  scene TEXT NOT NULL,
  recipe_id INTEGER REFERENCES recipes(id) ON DELETE SET NULL,
  recipe_json TEXT NOT NULL CHECK (json_valid(recipe_json)),
  parameters_json TEXT NOT NULL CHECK (json_valid(parameters_json)),
  results_json TEXT NOT NULL CHECK (json_valid(results_json)),
  wall_time_s REAL NOT NULL CHECK (wall_time_s >= 0),
  created_utc TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ','now'))
);
CREATE TABLE correlation_tables (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  source TEXT NOT NULL DEFAULT '',
  json TEXT NOT NULL CHECK (json_valid(json)),
  created_utc TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ','now'))
);
)sql",
      // 2: the mixes of a design (as recipes, in rank order), and settings
      R"sql(
CREATE TABLE design_mixes (
  design_id INTEGER NOT NULL REFERENCES designs(id) ON DELETE CASCADE,
  rank INTEGER NOT NULL,
  recipe_id INTEGER NOT NULL REFERENCES recipes(id) ON DELETE CASCADE,
  PRIMARY KEY (design_id, rank)
);
CREATE INDEX design_mixes_recipe ON design_mixes(recipe_id);
CREATE INDEX simulation_runs_recipe ON simulation_runs(recipe_id);
CREATE TABLE settings (
  key TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
)sql",
      // 3: a database seeded before data/tables/defaults.json existed had thesis_mix4 set as
      // its default table by the seeding, not by its user; the setting is kept under another
      // key, so that the shipped default source applies (docs/database.md)
      R"sql(
UPDATE settings SET key = 'default_correlation_table_when_seeded'
  WHERE key = 'default_correlation_table' AND value = 'thesis_mix4';
)sql",
  };
  return m;
}

}  // namespace

// ---------------------------------------------------------------- Statement

Statement::Statement(sqlite3* db, const std::string& sql, const std::string& db_path)
    : db_(db), sql_(sql), dbPath_(db_path) {
  const int rc =
      sqlite3_prepare_v2(db_, sql.c_str(), static_cast<int>(sql.size()), &stmt_, nullptr);
  if (rc != SQLITE_OK) fail("cannot prepare", rc);
}

Statement::Statement(Statement&& o) noexcept
    : db_(o.db_), stmt_(o.stmt_), sql_(std::move(o.sql_)), dbPath_(std::move(o.dbPath_)) {
  o.stmt_ = nullptr;
}

Statement::~Statement() {
  if (stmt_) sqlite3_finalize(stmt_);
}

void Statement::fail(const std::string& what, int rc) const {
  std::string sql = sql_;
  for (char& c : sql)
    if (c == '\n') c = ' ';
  if (sql.size() > 80) sql = sql.substr(0, 77) + "...";
  throw DatabaseError("database " + dbPath_ + ": " + what + " \"" + sql +
                      "\": " + errorText(db_, rc));
}

Statement& Statement::bind(int index, std::int64_t value) {
  const int rc = sqlite3_bind_int64(stmt_, index, value);
  if (rc != SQLITE_OK) fail("cannot bind parameter " + std::to_string(index) + " of", rc);
  return *this;
}

Statement& Statement::bind(int index, double value) {
  const int rc = sqlite3_bind_double(stmt_, index, value);
  if (rc != SQLITE_OK) fail("cannot bind parameter " + std::to_string(index) + " of", rc);
  return *this;
}

Statement& Statement::bind(int index, const std::string& value) {
  const int rc = sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()),
                                   SQLITE_TRANSIENT);
  if (rc != SQLITE_OK) fail("cannot bind parameter " + std::to_string(index) + " of", rc);
  return *this;
}

Statement& Statement::bindNull(int index) {
  const int rc = sqlite3_bind_null(stmt_, index);
  if (rc != SQLITE_OK) fail("cannot bind parameter " + std::to_string(index) + " of", rc);
  return *this;
}

Statement& Statement::bind(int index, const std::optional<std::int64_t>& value) {
  return value ? bind(index, *value) : bindNull(index);
}

Statement& Statement::bind(int index, const std::optional<double>& value) {
  return value ? bind(index, *value) : bindNull(index);
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail("cannot execute", rc);
}

void Statement::run() {
  while (step()) {
  }
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t Statement::columnInt(int col) const {
  return sqlite3_column_int64(stmt_, col);
}
double Statement::columnDouble(int col) const {
  return sqlite3_column_double(stmt_, col);
}
std::string Statement::columnText(int col) const {
  const unsigned char* t = sqlite3_column_text(stmt_, col);
  if (!t) return {};
  return std::string(reinterpret_cast<const char*>(t),
                     static_cast<size_t>(sqlite3_column_bytes(stmt_, col)));
}
bool Statement::columnIsNull(int col) const {
  return sqlite3_column_type(stmt_, col) == SQLITE_NULL;
}

// ----------------------------------------------------------------- Database

Database::Database(const std::string& path, Access access) : path_(path) {
  const int flags = (access == Access::ReadOnly ? SQLITE_OPEN_READONLY
                                                : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) |
                    SQLITE_OPEN_FULLMUTEX;
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = errorText(db_, rc);
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw DatabaseError("cannot open database " + path + ": " + msg);
  }
  // Wait for another connection's lock from the first read on (the schema version below),
  // not only once configured: a server's threads open the database side by side.
  sqlite3_busy_timeout(db_, 5000);
  try {
    checkSchemaVersion(access);
    if (access == Access::ReadWrite) {
      configure();
      migrate();
    } else {
      sqlite3_extended_result_codes(db_, 1);
      sqlite3_busy_timeout(db_, 5000);
    }
  } catch (const DatabaseError& e) {
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw DatabaseError(std::string("cannot open database ") + path + ": " + e.what());
  }
}

void Database::checkSchemaVersion(Access access) const {
  // Read before anything is written (even the journal mode), so that a file
  // sccmix cannot use is left exactly as it was.
  const int v = schemaVersion();
  const int latest = latestSchemaVersion();
  if (v < 0)
    throw DatabaseError("schema version " + std::to_string(v) + " is not one sccmix writes (0.." +
                        std::to_string(latest) + "): not a sccmix database, or a damaged one");
  if (v > latest)
    throw DatabaseError("schema version " + std::to_string(v) + " is newer than this sccmix's (" +
                        std::to_string(latest) + "); use a newer sccmix");
  if (access == Access::ReadOnly && v != latest)
    throw DatabaseError("schema version " + std::to_string(v) + " needs migrating to " +
                        std::to_string(latest) +
                        ", which needs write access; open it once where it can be written");
}

Database::~Database() {
  if (db_) sqlite3_close_v2(db_);
}

void Database::configure() {
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, 5000);
  // A file that is not a database fails here, on its first read.
  exec("PRAGMA foreign_keys = ON");
  if (path_ != ":memory:" && !path_.empty()) {
    Statement s = prepare("PRAGMA journal_mode = WAL");
    std::string mode = s.step() ? s.columnText(0) : "";
    if (mode != "wal")
      throw DatabaseError("cannot switch to WAL journal mode (got \"" + mode + "\")");
  }
  // WAL + NORMAL: always consistent; a commit may be lost only on power loss.
  exec("PRAGMA synchronous = NORMAL");
}

int Database::latestSchemaVersion() {
  return static_cast<int>(migrations().size());
}

int Database::schemaVersion() const {
  Statement s = prepare("PRAGMA user_version");
  return s.step() ? static_cast<int>(s.columnInt(0)) : 0;
}

std::string Database::journalMode() const {
  Statement s = prepare("PRAGMA journal_mode");
  return s.step() ? s.columnText(0) : "";
}

std::string Database::integrityCheck() const {
  Statement s = prepare("PRAGMA integrity_check");
  std::string out;
  while (s.step()) {
    if (!out.empty()) out += "; ";
    out += s.columnText(0);
  }
  return out;
}

void Database::migrate() {
  const int latest = latestSchemaVersion();
  // Read the version inside the write lock, so that two processes opening a
  // new database at once do not both migrate it.
  for (;;) {
    Transaction tx(*this);
    const int v = schemaVersion();
    if (v < 0 || v > latest)  // changed by another process since checkSchemaVersion
      throw DatabaseError("schema version " + std::to_string(v) + " is outside 0.." +
                          std::to_string(latest));
    if (v == latest) {
      tx.commit();
      return;
    }
    exec(migrations()[static_cast<size_t>(v)]);
    exec("PRAGMA user_version = " + std::to_string(v + 1));
    tx.commit();
  }
}

Statement Database::prepare(const std::string& sql) const {
  return Statement(db_, sql, path_);
}

void Database::exec(const std::string& sql) const {
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    std::string msg = err ? err : errorText(db_, rc);
    sqlite3_free(err);
    std::string head = sql;
    for (char& c : head)
      if (c == '\n') c = ' ';
    if (head.size() > 60) head = head.substr(0, 57) + "...";
    throw DatabaseError("database " + path_ + ": \"" + head + "\": " + msg);
  }
}

std::int64_t Database::lastInsertId() const {
  return sqlite3_last_insert_rowid(db_);
}

Database::Transaction::Transaction(Database& db) : db_(db), depth_(db.txDepth_) {
  if (depth_ == 0)
    db_.exec("BEGIN IMMEDIATE");
  else
    db_.exec("SAVEPOINT sp" + std::to_string(depth_));
  ++db_.txDepth_;
}

void Database::Transaction::commit() {
  if (done_) return;
  if (depth_ == 0)
    db_.exec("COMMIT");
  else
    db_.exec("RELEASE sp" + std::to_string(depth_));
  done_ = true;
  --db_.txDepth_;
}

Database::Transaction::~Transaction() {
  if (done_) return;
  --db_.txDepth_;
  // Never throw from a destructor: a failed rollback leaves SQLite to undo
  // the transaction when the connection closes.
  if (depth_ == 0) {
    sqlite3_exec(db_.db_, "ROLLBACK", nullptr, nullptr, nullptr);
  } else {
    const std::string sp = "sp" + std::to_string(depth_);
    sqlite3_exec(db_.db_, ("ROLLBACK TO " + sp + "; RELEASE " + sp).c_str(), nullptr, nullptr,
                 nullptr);
  }
}

void Database::transaction(const std::function<void()>& f) {
  Transaction tx(*this);
  f();
  tx.commit();
}

// ---------------------------------------------------------------- materials

std::int64_t Database::upsertMaterial(const MaterialRecord& m) {
  Transaction tx(*this);
  prepare(
      "INSERT INTO materials(name, kind, density_kg_m3, json) VALUES(?1, ?2, ?3, ?4) "
      "ON CONFLICT(name) DO UPDATE SET kind = excluded.kind, density_kg_m3 = "
      "excluded.density_kg_m3, "
      "json = excluded.json")
      .bind(1, m.name)
      .bind(2, m.kind)
      .bind(3, m.density_kg_m3)
      .bind(4, m.json)
      .run();
  Statement s = prepare("SELECT id FROM materials WHERE name = ?1");
  s.bind(1, m.name);
  const std::int64_t id = s.step() ? s.columnInt(0) : 0;
  tx.commit();
  return id;
}

std::vector<MaterialRecord> Database::listMaterials() const {
  std::vector<MaterialRecord> out;
  Statement s = prepare("SELECT id, name, kind, density_kg_m3, json FROM materials ORDER BY name");
  while (s.step())
    out.push_back(
        {s.columnInt(0), s.columnText(1), s.columnText(2), s.columnDouble(3), s.columnText(4)});
  return out;
}

// ------------------------------------------------------------------ recipes

std::int64_t Database::addRecipe(const RecipeRecord& r) {
  Transaction tx(*this);
  prepare("INSERT INTO recipes(name, source, json) VALUES(?1, ?2, ?3)")
      .bind(1, r.name)
      .bind(2, r.source)
      .bind(3, r.json)
      .run();
  const std::int64_t id = lastInsertId();
  tx.commit();
  return id;
}

namespace {
RecipeRecord recipeRow(const Statement& s) {
  return {s.columnInt(0), s.columnText(1), s.columnText(2), s.columnText(3), s.columnText(4)};
}
}  // namespace

std::optional<RecipeRecord> Database::recipe(std::int64_t id) const {
  Statement s = prepare("SELECT id, name, source, created_utc, json FROM recipes WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return recipeRow(s);
}

std::vector<RecipeRecord> Database::listRecipes() const {
  std::vector<RecipeRecord> out;
  Statement s = prepare("SELECT id, name, source, created_utc, json FROM recipes ORDER BY id");
  while (s.step()) out.push_back(recipeRow(s));
  return out;
}

// ------------------------------------------------------------------ designs

std::int64_t Database::addDesign(const DesignRecord& d, const std::vector<RecipeRecord>& mixes) {
  Transaction tx(*this);
  prepare("INSERT INTO designs(grade, objective, inputs_json, results_json) VALUES(?1, ?2, ?3, ?4)")
      .bind(1, d.grade)
      .bind(2, d.objective)
      .bind(3, d.inputs_json)
      .bind(4, d.results_json)
      .run();
  const std::int64_t design_id = lastInsertId();
  Statement link =
      prepare("INSERT INTO design_mixes(design_id, rank, recipe_id) VALUES(?1, ?2, ?3)");
  int rank = 1;
  for (RecipeRecord m : mixes) {
    if (m.source.empty()) m.source = "design:" + std::to_string(design_id);
    const std::int64_t rid = addRecipe(m);
    link.reset();
    link.bind(1, design_id).bind(2, rank++).bind(3, rid).run();
  }
  tx.commit();
  return design_id;
}

namespace {
DesignRecord designRow(const Database& db, const Statement& s) {
  DesignRecord d{s.columnInt(0),
                 s.columnText(1),
                 s.columnText(2),
                 s.columnText(3),
                 s.columnText(4),
                 s.columnText(5),
                 {}};
  Statement m = db.prepare("SELECT recipe_id FROM design_mixes WHERE design_id = ?1 ORDER BY rank");
  m.bind(1, d.id);
  while (m.step()) d.recipe_ids.push_back(m.columnInt(0));
  return d;
}
}  // namespace

std::optional<DesignRecord> Database::design(std::int64_t id) const {
  Statement s = prepare(
      "SELECT id, grade, objective, inputs_json, results_json, created_utc FROM designs WHERE id = "
      "?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return designRow(*this, s);
}

std::vector<DesignRecord> Database::listDesigns() const {
  std::vector<DesignRecord> out;
  Statement s = prepare(
      "SELECT id, grade, objective, inputs_json, results_json, created_utc FROM designs ORDER BY "
      "id");
  while (s.step()) out.push_back(designRow(*this, s));
  return out;
}

// ---------------------------------------------------------- simulation runs

std::int64_t Database::storeSimulationRun(const SimulationRunRecord& run) {
  Transaction tx(*this);
  prepare(
      "INSERT INTO simulation_runs(scene, recipe_id, recipe_json, parameters_json, results_json, "
      "wall_time_s) "
      "VALUES(?1, ?2, ?3, ?4, ?5, ?6)")
      .bind(1, run.scene)
      .bind(2, run.recipe_id)
      .bind(3, run.recipe_json.empty() ? std::string("{}") : run.recipe_json)
      .bind(4, run.parameters_json.empty() ? std::string("{}") : run.parameters_json)
      .bind(5, run.results_json.empty() ? std::string("{}") : run.results_json)
      .bind(6, run.wall_time_s)
      .run();
  const std::int64_t id = lastInsertId();
  tx.commit();
  return id;
}

bool Database::updateSimulationRun(std::int64_t id, const SimulationRunRecord& run) {
  Transaction tx(*this);
  prepare(
      "UPDATE simulation_runs SET scene = ?2, recipe_json = ?3, parameters_json = ?4, "
      "results_json = ?5, wall_time_s = ?6 WHERE id = ?1")
      .bind(1, id)
      .bind(2, run.scene)
      .bind(3, run.recipe_json.empty() ? std::string("{}") : run.recipe_json)
      .bind(4, run.parameters_json.empty() ? std::string("{}") : run.parameters_json)
      .bind(5, run.results_json.empty() ? std::string("{}") : run.results_json)
      .bind(6, run.wall_time_s)
      .run();
  const bool changed = sqlite3_changes(db_) > 0;
  tx.commit();
  return changed;
}

namespace {
constexpr const char* kRunColumns =
    "SELECT id, scene, recipe_id, recipe_json, parameters_json, results_json, wall_time_s, "
    "created_utc "
    "FROM simulation_runs";
SimulationRunRecord runRow(const Statement& s) {
  SimulationRunRecord r;
  r.id = s.columnInt(0);
  r.scene = s.columnText(1);
  if (!s.columnIsNull(2)) r.recipe_id = s.columnInt(2);
  r.recipe_json = s.columnText(3);
  r.parameters_json = s.columnText(4);
  r.results_json = s.columnText(5);
  r.wall_time_s = s.columnDouble(6);
  r.created_utc = s.columnText(7);
  return r;
}
}  // namespace

std::optional<SimulationRunRecord> Database::simulationRun(std::int64_t id) const {
  Statement s = prepare(std::string(kRunColumns) + " WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return runRow(s);
}

std::vector<SimulationRunRecord> Database::listSimulationRuns() const {
  std::vector<SimulationRunRecord> out;
  Statement s = prepare(std::string(kRunColumns) + " ORDER BY id");
  while (s.step()) out.push_back(runRow(s));
  return out;
}

// ------------------------------------------------------- correlation tables

std::int64_t Database::upsertCorrelationTable(const CorrelationTableRecord& t) {
  Transaction tx(*this);
  prepare(
      "INSERT INTO correlation_tables(name, source, json) VALUES(?1, ?2, ?3) "
      "ON CONFLICT(name) DO UPDATE SET source = excluded.source, json = excluded.json, "
      "created_utc = strftime('%Y-%m-%dT%H:%M:%SZ','now')")
      .bind(1, t.name)
      .bind(2, t.source)
      .bind(3, t.json)
      .run();
  Statement s = prepare("SELECT id FROM correlation_tables WHERE name = ?1");
  s.bind(1, t.name);
  const std::int64_t id = s.step() ? s.columnInt(0) : 0;
  tx.commit();
  return id;
}

bool Database::deleteCorrelationTable(const std::string& name) {
  Transaction tx(*this);
  prepare("DELETE FROM correlation_tables WHERE name = ?1").bind(1, name).run();
  const bool changed = sqlite3_changes(db_) > 0;
  tx.commit();
  return changed;
}

void Database::seedCorrelationTable(const CorrelationTableRecord& t) {
  Transaction tx(*this);
  prepare("INSERT OR IGNORE INTO correlation_tables(name, source, json) VALUES(?1, ?2, ?3)")
      .bind(1, t.name)
      .bind(2, t.source)
      .bind(3, t.json)
      .run();
  tx.commit();
}

namespace {
constexpr const char* kTableColumns =
    "SELECT id, name, source, json, created_utc FROM correlation_tables";
CorrelationTableRecord tableRow(const Statement& s) {
  return {s.columnInt(0), s.columnText(1), s.columnText(2), s.columnText(3), s.columnText(4)};
}
}  // namespace

std::optional<CorrelationTableRecord> Database::correlationTable(const std::string& name) const {
  Statement s = prepare(std::string(kTableColumns) + " WHERE name = ?1");
  s.bind(1, name);
  if (!s.step()) return std::nullopt;
  return tableRow(s);
}

std::optional<CorrelationTableRecord> Database::correlationTable(std::int64_t id) const {
  Statement s = prepare(std::string(kTableColumns) + " WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return tableRow(s);
}

std::vector<CorrelationTableRecord> Database::listCorrelationTables() const {
  std::vector<CorrelationTableRecord> out;
  Statement s = prepare(std::string(kTableColumns) + " ORDER BY id");
  while (s.step()) out.push_back(tableRow(s));
  return out;
}

std::optional<CorrelationTableRecord> Database::defaultCorrelationTable() const {
  const auto name = setting("default_correlation_table");
  if (name) return correlationTable(*name);
  return correlationTable(std::string("thesis_mix4"));
}

void Database::setDefaultCorrelationTable(const std::string& name) {
  if (!correlationTable(name))
    throw DatabaseError("database " + path_ + ": no correlation table named " + name);
  setSetting("default_correlation_table", name);
}

// ----------------------------------------------------------------- settings

std::optional<std::string> Database::setting(const std::string& key) const {
  Statement s = prepare("SELECT value FROM settings WHERE key = ?1");
  s.bind(1, key);
  if (!s.step()) return std::nullopt;
  return s.columnText(0);
}

void Database::setSetting(const std::string& key, const std::string& value) {
  Transaction tx(*this);
  prepare(
      "INSERT INTO settings(key, value) VALUES(?1, ?2) ON CONFLICT(key) DO UPDATE SET value = "
      "excluded.value")
      .bind(1, key)
      .bind(2, value)
      .run();
  tx.commit();
}

DatabaseCounts Database::counts() const {
  auto count = [this](const char* table) {
    Statement s = prepare(std::string("SELECT count(*) FROM ") + table);
    return s.step() ? s.columnInt(0) : 0;
  };
  DatabaseCounts c;
  c.materials = count("materials");
  c.recipes = count("recipes");
  c.designs = count("designs");
  c.runs = count("simulation_runs");
  c.tables = count("correlation_tables");
  return c;
}

// ---------------------------------------------------------- project helper

namespace {

/// An existing database file that this process may not write, or whose directory it may not
/// write (SQLite keeps its journal beside the file).
bool notWritable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path == ":memory:" || !fs::exists(path, ec)) return false;
  const fs::path dir =
      fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  return ::access(path.c_str(), W_OK) != 0 || ::access(dir.c_str(), W_OK | X_OK) != 0;
}

}  // namespace

std::unique_ptr<Database> openProjectDatabase(const AppContext& ctx, DbUse use) {
  namespace fs = std::filesystem;
  const std::string path = ctx.dbPath();
  if (use == DbUse::Read && notWritable(path))
    return std::make_unique<Database>(path, Database::Access::ReadOnly);
  auto db = std::make_unique<Database>(path);
  // Seed once: the default correlation table and the material library.
  if (!db->setting("seeded")) {
    Database::Transaction tx(*db);
    const fs::path table = fs::path(ctx.dataDir()) / "tables" / "thesis_mix4.json";
    // The file of data/ if present, else the same numbers built into core.
    nlohmann::json j;
    if (fs::exists(table)) {
      j = readJsonFile(table.string(), "correlation table");
    } else {
      const core::CorrelationTable t = core::thesisMix4Table();
      j = {{"name", t.name},
           {"source", t.source + " (built in: " + table.string() + " not found)"},
           {"density_kg_m3", t.density_kg_m3},
           {"yield_stress_pa", t.yield_stress_pa},
           {"plastic_viscosity_pa_s", t.plastic_viscosity_pa_s},
           {"t500_s", t.t500_s},
           {"lbox_t200_s", t.t200_s},
           {"lbox_t400_s", t.t400_s},
           {"lbox_level_off_s", t.level_off_s}};
    }
    CorrelationTableRecord rec;
    rec.name = j.value("name", std::string("thesis_mix4"));
    rec.source = j.value("source", table.string());
    rec.json = j.dump();
    // No default table is set here: without one set by `db import --default`, predictions
    // take data/tables/defaults.json (app/FlowSource.h).
    db->seedCorrelationTable(rec);
    const fs::path mats = fs::path(ctx.dataDir()) / "materials.json";
    const nlohmann::json mj = readJsonFile(mats.string(), "material library");
    if (mj.contains("materials") && mj.at("materials").is_object())
      for (const auto& [name, m] : mj.at("materials").items()) {
        MaterialRecord mr;
        mr.name = name;
        mr.kind = m.value("kind", std::string());
        mr.density_kg_m3 = m.value("density_kg_m3", 1.0);
        mr.json = m.dump();
        db->upsertMaterial(mr);
      }
    db->setSetting("seeded", "1");
    tx.commit();
  }
  return db;
}

}  // namespace sccmix::app

#include "DbCommand.h"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <regex>

#include "AppContext.h"
#include "DataFiles.h"
#include "JsonFile.h"
#include "RecipeFile.h"
#include "TextTable.h"
#include "Warnings.h"
#include "core/Errors.h"

namespace sccmix::app {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

const std::vector<std::string>& kinds() {
  static const std::vector<std::string> k = {"recipe", "design", "run", "table", "material"};
  return k;
}

bool isKind(const std::string& k) {
  return std::find(kinds().begin(), kinds().end(), k) != kinds().end();
}

/// "recipes" -> "recipe" (list takes the plural).
std::string singular(std::string k) {
  if (k == "runs" || k == "simulation_runs") return "run";
  if (k.size() > 1 && k.back() == 's') k.pop_back();
  return k;
}

json parseStored(const std::string& text, const std::string& what) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw DatabaseError("stored " + what + " is not valid JSON: " + e.what());
  }
}

[[noreturn]] void notFound(const DbRef& ref, const Database& db) {
  throw DatabaseError("database " + db.path() + ": no " + ref.str());
}

}  // namespace

std::string DbRef::str() const {
  std::string s = kind + ":" + (name.empty() ? std::to_string(id) : name);
  if (mix) s += ":" + std::to_string(*mix);
  return s;
}

bool looksLikeDbRef(const std::string& text) {
  const auto colon = text.find(':');
  return colon != std::string::npos && isKind(text.substr(0, colon));
}

namespace {

/// A database id or mix number of `text`: digits only (the patterns below), at most `max`.
std::int64_t idNumber(const std::string& digits, const std::string& text, std::int64_t max) {
  errno = 0;
  const unsigned long long v = std::strtoull(digits.c_str(), nullptr, 10);
  if (errno == ERANGE || v > static_cast<unsigned long long>(max))
    throw core::UsageError(text + ": " + digits +
                           " is not an id of the database (ids run from 1 to " +
                           std::to_string(max) + ")");
  return static_cast<std::int64_t>(v);
}

}  // namespace

std::optional<DbRef> parseDbRef(const std::string& text, const std::string& default_kind) {
  constexpr std::int64_t kMaxId = std::numeric_limits<std::int64_t>::max();  // SQLite's rowid
  constexpr std::int64_t kMaxMix = std::numeric_limits<int>::max();
  static const std::regex plain("^[0-9]+$");
  static const std::regex full("^([a-z]+):([0-9]+)(?::([0-9]+))?$");
  static const std::regex named("^table:([A-Za-z0-9_.-]+)$");
  std::smatch m;
  if (std::regex_match(text, plain)) {
    if (!isKind(default_kind))
      throw core::UsageError("--kind " + default_kind +
                             ": not one of recipe, design, run, table, material");
    return DbRef{default_kind, idNumber(text, text, kMaxId), "", std::nullopt};
  }
  if (std::regex_match(text, m, full)) {
    DbRef r{m[1].str(), idNumber(m[2].str(), text, kMaxId), "", std::nullopt};
    if (!isKind(r.kind)) return std::nullopt;
    if (m[3].matched) {
      if (r.kind != "design")
        throw core::UsageError(text + ": only a design takes a mix number (design:N:K)");
      r.mix = static_cast<int>(idNumber(m[3].str(), text, kMaxMix));
      if (*r.mix < 1) throw core::UsageError(text + ": mix numbers start at 1");
    }
    return r;
  }
  if (std::regex_match(text, m, named)) return DbRef{"table", 0, m[1].str(), std::nullopt};
  if (looksLikeDbRef(text))
    throw core::UsageError(
        text + ": not a database id (recipe:N, design:N[:K], run:N, table:N|NAME, material:N)");
  return std::nullopt;
}

json recipeJsonFromDb(const Database& db, const DbRef& ref, std::string* source) {
  std::int64_t rid = 0;
  if (ref.kind == "recipe") {
    rid = ref.id;
  } else if (ref.kind == "design") {
    const auto d = db.design(ref.id);
    if (!d) notFound(ref, db);
    const int k = ref.mix.value_or(1);
    if (k > static_cast<int>(d->recipe_ids.size()))
      throw DatabaseError("database " + db.path() + ": design:" + std::to_string(ref.id) + " has " +
                          std::to_string(d->recipe_ids.size()) + " mixes, no mix " +
                          std::to_string(k));
    rid = d->recipe_ids[static_cast<size_t>(k - 1)];
  } else {
    throw core::UsageError(ref.str() + " is not a recipe (give recipe:N or design:N:K)");
  }
  const auto r = db.recipe(rid);
  if (!r) notFound(DbRef{"recipe", rid, "", std::nullopt}, db);
  if (source) *source = db.path() + ": recipe:" + std::to_string(rid);
  return parseStored(r->json, "recipe:" + std::to_string(rid));
}

ordered_json recordJson(const Database& db, const DbRef& ref) {
  ordered_json j;
  if (ref.kind == "recipe" || (ref.kind == "design" && ref.mix)) {
    std::string source;
    const json rj = recipeJsonFromDb(db, ref, &source);
    return ordered_json::parse(rj.dump());
  }
  if (ref.kind == "design") {
    const auto d = db.design(ref.id);
    if (!d) notFound(ref, db);
    j["id"] = "design:" + std::to_string(d->id);
    j["grade"] = d->grade;
    j["objective"] = d->objective;
    j["created_utc"] = d->created_utc;
    ordered_json ids = ordered_json::array();
    for (auto id : d->recipe_ids) ids.push_back("recipe:" + std::to_string(id));
    j["recipes"] = ids;
    j["inputs"] = ordered_json::parse(d->inputs_json);
    j["results"] = ordered_json::parse(d->results_json);
    return j;
  }
  if (ref.kind == "run") {
    const auto r = db.simulationRun(ref.id);
    if (!r) notFound(ref, db);
    j["id"] = "run:" + std::to_string(r->id);
    j["scene"] = r->scene;
    j["recipe_id"] =
        r->recipe_id ? ordered_json("recipe:" + std::to_string(*r->recipe_id)) : ordered_json();
    j["wall_time_s"] = r->wall_time_s;
    j["created_utc"] = r->created_utc;
    j["recipe"] = ordered_json::parse(r->recipe_json);
    j["parameters"] = ordered_json::parse(r->parameters_json);
    j["results"] = ordered_json::parse(r->results_json);
    return j;
  }
  if (ref.kind == "table") {
    const auto t = ref.name.empty() ? db.correlationTable(ref.id) : db.correlationTable(ref.name);
    if (!t) notFound(ref, db);
    return ordered_json::parse(t->json);
  }
  if (ref.kind == "material") {
    for (const auto& m : db.listMaterials())
      if (m.id == ref.id) {
        j["id"] = "material:" + std::to_string(m.id);
        j["name"] = m.name;
        j["material"] = ordered_json::parse(m.json);
        return j;
      }
    notFound(ref, db);
  }
  throw core::UsageError("unknown kind " + ref.kind);
}

void setupDbCommand(CLI::App& parent, AppContext& ctx) {
  auto* db = parent.add_subcommand(
      "db", "The project database (--db PATH, else $SCCMIX_DB, else ./sccmix.db)");
  db->require_subcommand(1);
  db->footer(
      "IDs: recipe:N, design:N (design:N:K = its K-th mix, a recipe), run:N, table:N or "
      "table:NAME, "
      "material:N; a plain integer is a recipe (or of --kind).");

  auto lo = std::make_shared<DbCommandOptions>();
  auto* list = db->add_subcommand("list", "List the rows of one kind, or count every kind");
  list->add_option("KIND", lo->what,
                   "recipes, designs, runs, tables or materials (default: a count of each)")
      ->check(CLI::IsMember({"recipes", "designs", "runs", "tables", "materials", "recipe",
                             "design", "run", "table", "material"}));
  list->add_flag("--json", lo->json, "JSON output");
  list->callback([lo, &ctx] { runDbList(*lo, ctx); });

  auto so = std::make_shared<DbCommandOptions>();
  auto* show = db->add_subcommand("show", "Show one row (JSON)");
  show->add_option("ID", so->what, "recipe:N, design:N[:K], run:N, table:N|NAME, material:N")
      ->required();
  show->add_option("--kind", so->kind, "Kind of a plain integer ID")->default_val("recipe");
  show->add_flag("--json", so->json, "JSON output (the default; kept for symmetry)");
  show->callback([so, &ctx] { runDbShow(*so, ctx); });

  auto eo = std::make_shared<DbCommandOptions>();
  auto* exp = db->add_subcommand(
      "export", "Write one row's JSON (a recipe: recipe JSON v1) to stdout or a file");
  exp->add_option("ID", eo->what, "recipe:N, design:N[:K], run:N, table:N|NAME")->required();
  exp->add_option("--kind", eo->kind, "Kind of a plain integer ID")->default_val("recipe");
  exp->add_option("--out", eo->out, "Output file (written atomically; default: stdout)");
  exp->callback([eo, &ctx] { runDbExport(*eo, ctx); });

  auto io = std::make_shared<DbCommandOptions>();
  auto* imp = db->add_subcommand(
      "import", "Import a recipe JSON v1 (or a correlation table) into the database");
  imp->add_option("FILE", io->what, "Recipe file, reference mix id (mix1 ... mix8), or table file")
      ->required();
  imp->add_option("--kind", io->kind, "recipe (default) or table")
      ->default_val("recipe")
      ->check(CLI::IsMember({"recipe", "table"}));
  imp->add_option("--name", io->name,
                  "Name to store (default: the recipe's name / the table's name)");
  imp->add_flag("--default", io->make_default,
                "With --kind table: predictions use this table from now on");
  imp->add_flag("--replace", io->replace,
                "With --kind table: replace a stored table of the same name (the shipped "
                "default among them); without it such an import is refused");
  imp->add_flag("--json", io->json, "JSON output");
  imp->callback([io, &ctx] { runDbImport(*io, ctx); });
}

ordered_json dbListRows(const Database& db, const std::string& kind) {
  ordered_json rows = ordered_json::array();
  if (kind == "recipe") {
    for (const auto& r : db.listRecipes())
      rows.push_back({{"id", "recipe:" + std::to_string(r.id)},
                      {"name", r.name},
                      {"source", r.source},
                      {"created_utc", r.created_utc}});
  } else if (kind == "design") {
    for (const auto& d : db.listDesigns())
      rows.push_back({{"id", "design:" + std::to_string(d.id)},
                      {"grade", d.grade},
                      {"objective", d.objective},
                      {"mixes", d.recipe_ids.size()},
                      {"created_utc", d.created_utc}});
  } else if (kind == "run") {
    for (const auto& r : db.listSimulationRuns())
      rows.push_back(
          {{"id", "run:" + std::to_string(r.id)},
           {"scene", r.scene},
           {"recipe_id", r.recipe_id ? "recipe:" + std::to_string(*r.recipe_id) : std::string()},
           {"wall_time_s", r.wall_time_s},
           {"created_utc", r.created_utc}});
  } else if (kind == "table") {
    const auto def = db.defaultCorrelationTable();
    for (const auto& t : db.listCorrelationTables())
      rows.push_back({{"id", "table:" + std::to_string(t.id)},
                      {"name", t.name},
                      {"default", def && def->name == t.name},
                      {"source", t.source},
                      {"created_utc", t.created_utc}});
  } else if (kind == "material") {
    for (const auto& m : db.listMaterials())
      rows.push_back({{"id", "material:" + std::to_string(m.id)},
                      {"name", m.name},
                      {"kind", m.kind},
                      {"density_kg_m3", m.density_kg_m3}});
  }
  return rows;
}

namespace {

/// The text table of dbListRows.
TextTable dbListTable(const ordered_json& rows, const std::string& kind) {
  auto str = [](const ordered_json& v) { return v.get<std::string>(); };
  std::vector<std::string> header;
  if (kind == "recipe") header = {"id", "name", "source", "created"};
  if (kind == "design") header = {"id", "grade", "objective", "mixes", "created"};
  if (kind == "run") header = {"id", "scene", "recipe", "wall time s", "created"};
  if (kind == "table") header = {"id", "name", "default", "source"};
  if (kind == "material") header = {"id", "name", "kind", "density kg/m3"};
  TextTable t(header);
  for (const auto& r : rows) {
    if (kind == "recipe") {
      t.addRow({str(r["id"]), str(r["name"]), str(r["source"]), str(r["created_utc"])});
    } else if (kind == "design") {
      t.addRow({str(r["id"]), str(r["grade"]), str(r["objective"]),
                std::to_string(r["mixes"].get<std::size_t>()), str(r["created_utc"])});
    } else if (kind == "run") {
      t.addRow({str(r["id"]), str(r["scene"]), str(r["recipe_id"]),
                fixed(r["wall_time_s"].get<double>(), 2), str(r["created_utc"])});
    } else if (kind == "table") {
      const std::string source = str(r["source"]);
      t.addRow({str(r["id"]), str(r["name"]), r["default"].get<bool>() ? "yes" : "",
                source.size() > 60 ? source.substr(0, 57) + "..." : source});
    } else if (kind == "material") {
      t.addRow({str(r["id"]), str(r["name"]), str(r["kind"]),
                fixed(r["density_kg_m3"].get<double>(), 0)});
    }
  }
  return t;
}

}  // namespace

void runDbList(const DbCommandOptions& o, const AppContext& ctx) {
  auto db = openProjectDatabase(ctx, DbUse::Read);
  const std::string kind = o.what.empty() ? "" : singular(o.what);
  ordered_json j;
  j["database"] = db->path();
  if (kind.empty()) {
    const auto c = db->counts();
    j["schema_version"] = db->schemaVersion();
    j["counts"] = {{"recipes", c.recipes},
                   {"designs", c.designs},
                   {"runs", c.runs},
                   {"tables", c.tables},
                   {"materials", c.materials}};
    if (o.json) {
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::cout << "database " << db->path() << " (schema " << db->schemaVersion() << ")\n";
    TextTable t({"kind", "rows"});
    for (const auto& [k, v] : j["counts"].items())
      t.addRow({k, std::to_string(v.get<std::int64_t>())});
    std::cout << t.str();
    return;
  }
  const ordered_json rows = dbListRows(*db, kind);
  if (o.json) {
    j[kind + "s"] = rows;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << dbListTable(rows, kind).str();
}

namespace {
DbRef requireRef(const DbCommandOptions& o) {
  const auto ref = parseDbRef(o.what, o.kind.empty() ? "recipe" : o.kind);
  if (!ref)
    throw core::UsageError(
        o.what + ": not a database id (recipe:N, design:N[:K], run:N, table:N|NAME, material:N)");
  return *ref;
}
}  // namespace

void runDbShow(const DbCommandOptions& o, const AppContext& ctx) {
  const DbRef ref = requireRef(o);
  auto db = openProjectDatabase(ctx, DbUse::Read);
  std::cout << recordJson(*db, ref).dump(2) << "\n";
}

void runDbExport(const DbCommandOptions& o, const AppContext& ctx) {
  const DbRef ref = requireRef(o);
  auto db = openProjectDatabase(ctx, DbUse::Read);
  const std::string text = recordJson(*db, ref).dump(2) + "\n";
  if (o.out.empty())
    std::cout << text;
  else
    writeFileAtomically(o.out, text);
}

void runDbImport(const DbCommandOptions& o, const AppContext& ctx) {
  ordered_json out;
  if (o.kind == "table") {
    const json j = readJsonFile(o.what, "correlation table");
    const core::CorrelationTable t = correlationTableFromJson(j, o.what);  // validates
    CorrelationTableRecord rec;
    rec.name = o.name.empty() ? t.name : o.name;
    if (rec.name.empty())
      throw core::InputError(o.what + ": name", "missing", "give the table a name (--name)");
    rec.source = t.source.empty() ? o.what : t.source;
    json stored = j;
    stored["name"] = rec.name;
    rec.json = stored.dump();
    auto db = openProjectDatabase(ctx);
    if (const auto old = db->correlationTable(rec.name); old && !o.replace)
      throw core::InputError("table name", "\"" + rec.name + "\"",
                             "already stored as table:" + std::to_string(old->id) +
                                 " (source: " + old->source +
                                 "); give --replace to replace it, or --name for a new name");
    std::int64_t id = 0;
    db->transaction([&] {
      id = db->upsertCorrelationTable(rec);
      if (o.make_default) db->setDefaultCorrelationTable(rec.name);
    });
    out["id"] = "table:" + std::to_string(id);
    out["name"] = rec.name;
    out["default"] =
        db->defaultCorrelationTable() && db->defaultCorrelationTable()->name == rec.name;
  } else {
    if (o.make_default) throw core::UsageError("--default applies to --kind table only");
    const std::string path = resolveRecipePath(o.what, ctx);
    json j = readJsonFile(path, "recipe");
    const LoadedRecipe loaded = [&] {
      try {
        return parseRecipe(j, ctx.materials(), path);
      } catch (const core::InputError& e) {
        throw core::InputError("recipe " + path + ": " + e.field(), e.value(), e.limit());
      }
    }();
    printWarnings(ctx, loaded.warnings);
    if (!j.contains("schema")) j["schema"] = "sccmix.recipe/1";
    RecipeRecord rec;
    rec.name = o.name.empty() ? loaded.recipe.name : o.name;
    rec.source = path;
    rec.json = j.dump();
    auto db = openProjectDatabase(ctx);
    const auto id = db->addRecipe(rec);
    out["id"] = "recipe:" + std::to_string(id);
    out["name"] = rec.name;
  }
  if (o.json)
    std::cout << out.dump(2) << "\n";
  else
    std::cout << "imported " << out["id"].get<std::string>() << " ("
              << out["name"].get<std::string>() << ")\n";
}

}  // namespace sccmix::app

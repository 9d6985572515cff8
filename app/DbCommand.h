#pragma once
// `sccmix db`: the project database (--db PATH, else $SCCMIX_DB, else
// ./sccmix.db).
//
//   sccmix db list [recipes|designs|runs|tables|materials] [--json]
//   sccmix db show ID [--json]
//   sccmix db export ID [--out FILE]
//   sccmix db import FILE [--kind recipe|table] [--name NAME] [--default] [--json]
//     (--default: make an imported table the one predictions use)
//
// IDs name a kind and a row: `recipe:3`, `design:2`, `run:5`, `table:1`
// (or a table by name, `table:thesis_mix4`), `material:4`; `design:2:3` is the
// third mix of design 2 (a recipe). A plain integer `3` is a recipe, or of
// the kind given by `--kind`.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "AppContext.h"
#include "Database.h"

namespace sccmix::app {

struct DbRef {
  std::string kind;        ///< recipe, design, run, table, material
  std::int64_t id = 0;     ///< row id (0 when `name` is used)
  std::string name;        ///< table by name
  std::optional<int> mix;  ///< design:N:K -> K (1-based)
  std::string str() const;
};

/// Parses `kind:N`, `design:N:K`, `table:NAME`, or a plain integer (of
/// `default_kind`). std::nullopt when `text` is none of these (e.g. a file
/// path or a reference mix id).
std::optional<DbRef> parseDbRef(const std::string& text,
                                const std::string& default_kind = "recipe");

/// Whether `text` looks like a database reference (kind:...), for commands
/// that take either a reference or a recipe file.
bool looksLikeDbRef(const std::string& text);

/// The recipe JSON v1 a reference names: recipe:N or design:N[:K] (K default
/// 1). Throws core::UsageError for another kind, core::FileError (DatabaseError) for a
/// missing row.
nlohmann::json recipeJsonFromDb(const Database& db, const DbRef& ref,
                                std::string* source = nullptr);

/// The full record a reference names, as JSON (for show and export).
nlohmann::ordered_json recordJson(const Database& db, const DbRef& ref);

/// `db list KIND --json`'s rows of one kind (recipe, design, run, table, material).
nlohmann::ordered_json dbListRows(const Database& db, const std::string& kind);

struct DbCommandOptions {
  std::string what;  ///< list: the kind; show/export: the ID; import: the file
  std::string kind;  ///< --kind
  std::string out;   ///< --out
  std::string name;  ///< --name
  bool json = false;
  bool make_default = false;  ///< import --kind table --default
  bool replace = false;       ///< import --kind table --replace: a table of that name is replaced
};

void setupDbCommand(CLI::App& parent, AppContext& ctx);
void runDbList(const DbCommandOptions& options, const AppContext& ctx);
void runDbShow(const DbCommandOptions& options, const AppContext& ctx);
void runDbExport(const DbCommandOptions& options, const AppContext& ctx);
void runDbImport(const DbCommandOptions& options, const AppContext& ctx);

}  // namespace sccmix::app

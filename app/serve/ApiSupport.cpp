#include "serve/ApiSupport.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <mutex>

#include "Commands.h"
#include "Database.h"
#include "DbCommand.h"
#include "JsonFile.h"
#include "TextTable.h"
#include "core/Errors.h"

namespace sccmix::app::serve {

using nlohmann::json;
using nlohmann::ordered_json;

HttpError::HttpError(int status, const std::string& message, ordered_json extra)
    : std::runtime_error(message), status_(status) {
  body_["error"] = message;
  if (extra.is_object())
    for (auto& [k, v] : extra.items()) body_[k] = v;
}

void sendJson(httplib::Response& res, const ordered_json& j, int status) {
  res.status = status;
  res.set_content(j.dump(), "application/json");
}

void sendDownload(httplib::Response& res, const std::string& text, const std::string& type,
                  const std::string& filename) {
  res.set_header("Content-Disposition", "attachment; filename=\"" + filename + "\"");
  res.set_content(text, type);
}

namespace {

void fail(httplib::Response& res, int status, const std::string& message,
          const ordered_json& extra = ordered_json::object()) {
  sendJson(res, HttpError(status, message, extra).body(), status);
}

}  // namespace

httplib::Server::Handler api(std::function<void(const httplib::Request&, httplib::Response&)> fn) {
  return [fn = std::move(fn)](const httplib::Request& req, httplib::Response& res) {
    try {
      fn(req, res);
    } catch (const HttpError& e) {
      sendJson(res, e.body(), e.status());
    } catch (const core::InputError& e) {
      fail(res, 400, e.what(), {{"field", e.field()}, {"value", e.value()}, {"limit", e.limit()}});
    } catch (const DatabaseError& e) {
      // a row that is not there is the request's fault; anything else the database's
      const std::string m = e.what();
      fail(res,
           m.find(": no ") != std::string::npos || m.find(" has ") != std::string::npos ? 404 : 500,
           m);
    } catch (const core::Error& e) {
      switch (e.code()) {
        case core::ExitCode::Input:
        case core::ExitCode::Usage:
          fail(res, 400, e.what());
          break;
        case core::ExitCode::Infeasible:
          fail(res, 422, e.what());
          break;
        default:
          fail(res, 500, e.what());
      }
    } catch (const json::exception& e) {
      fail(res, 400, std::string("the request's JSON: ") + e.what());
    } catch (const std::exception& e) {
      fail(res, 500, std::string("internal error: ") + e.what());
    }
  };
}

json requestJson(const httplib::Request& req) {
  if (req.body.empty()) return json::object();
  const json j = parseJsonText(req.body, "the request body");
  if (!j.is_object())
    throw core::InputError("the request body", j.type_name(), "must be a JSON object");
  return j;
}

namespace {

const Field* findField(const std::vector<Field>& fields, const std::string& key) {
  for (const Field& f : fields)
    if (key == f.key) return &f;
  return nullptr;
}

[[noreturn]] void wrongType(const std::string& key, const json& v, const char* what) {
  throw core::InputError(key, v.dump(), std::string("must be ") + what);
}

}  // namespace

std::vector<std::string> fieldArgs(const json& body, const std::vector<Field>& fields,
                                   const std::vector<std::string>& passed) {
  std::vector<std::string> args;
  for (const auto& [key, v] : body.items()) {
    if (std::find(passed.begin(), passed.end(), key) != passed.end()) continue;
    const Field* f = findField(fields, key);
    if (!f) {
      std::string known;
      for (const Field& g : fields) known += (known.empty() ? "" : ", ") + std::string(g.key);
      for (const auto& p : passed) known += (known.empty() ? "" : ", ") + p;
      throw core::InputError(key, v.dump(), "unknown field (known: " + known + ")");
    }
    if (v.is_null()) continue;
    const std::string flag = f->flag;
    switch (f->type) {
      case FieldType::String:
        if (!v.is_string()) wrongType(key, v, "a string");
        args.push_back(flag + "=" + v.get<std::string>());
        break;
      case FieldType::Number:
      case FieldType::Integer:
        if (!v.is_number()) wrongType(key, v, "a number");
        args.push_back(flag + "=" + v.dump());
        break;
      case FieldType::Boolean:
        if (!v.is_boolean()) wrongType(key, v, "true or false");
        if (v.get<bool>()) args.push_back(flag);
        break;
      case FieldType::StringList: {
        if (!v.is_array() || v.empty()) wrongType(key, v, "a non-empty array of strings");
        std::string list;
        for (const auto& s : v) {
          if (!s.is_string() || s.get<std::string>().empty() ||
              s.get<std::string>().find(',') != std::string::npos)
            wrongType(key, v, "an array of non-empty strings without commas");
          list += (list.empty() ? "" : ",") + s.get<std::string>();
        }
        args.push_back(flag + "=" + list);
        break;
      }
    }
  }
  return args;
}

namespace {

/// Thrown once the command line is parsed and checked, before any command would run.
struct Checked {};

/// `message` with every flag of `fields` replaced by its JSON key; `field` gets the first.
std::string renamedFlags(std::string message, const std::vector<Field>& fields,
                         std::string& field) {
  std::vector<const Field*> byLength;
  for (const Field& f : fields) byLength.push_back(&f);
  std::sort(byLength.begin(), byLength.end(), [](const Field* a, const Field* b) {
    return std::string(a->flag).size() > std::string(b->flag).size();
  });
  std::size_t first = std::string::npos;
  for (const Field* f : byLength) {
    const std::string flag = f->flag;
    for (std::size_t at = message.find(flag); at != std::string::npos;
         at = message.find(flag, at)) {
      const std::size_t end = at + flag.size();
      const bool whole =
          end == message.size() ||
          !(std::isalnum(static_cast<unsigned char>(message[end])) || message[end] == '-');
      if (!whole) {
        at = end;
        continue;
      }
      message.replace(at, flag.size(), f->key);
      if (at < first) {
        first = at;
        field = f->key;
      }
      at += std::string(f->key).size();
    }
  }
  return message;
}

}  // namespace

void checkCommandLine(const std::vector<std::string>& args, const std::vector<Field>& fields) {
  // The help texts of `simulate` read data/sim/defaults.json through a cache that is filled
  // on first use; one check at a time keeps it from being filled from two threads.
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  AppContext scratch;
  CLI::App cli;
  setupCommands(cli, scratch);
  cli.parse_complete_callback([] { throw Checked{}; });
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11's order
  try {
    cli.parse(reversed);
  } catch (const Checked&) {
    return;
  } catch (const CLI::ParseError& e) {
    std::string field;
    const std::string message = renamedFlags(e.what(), fields, field);
    throw HttpError(400, message,
                    field.empty() ? ordered_json::object() : ordered_json{{"field", field}});
  }
}

void withFieldNames(const std::vector<Field>& fields, const std::function<void()>& fn) {
  try {
    fn();
  } catch (const core::InputError& e) {
    for (const Field& f : fields)
      if (e.field() == f.flag) throw core::InputError(f.key, e.value(), e.limit());
    throw;
  } catch (const core::UsageError& e) {
    std::string field;
    const std::string message = renamedFlags(e.what(), fields, field);
    throw HttpError(400, message,
                    field.empty() ? ordered_json::object() : ordered_json{{"field", field}});
  }
}

ordered_json tableJson(const TextTable& t) {
  return {{"header", t.header()}, {"rows", t.rows()}};
}

std::optional<std::string> optString(const json& body, const std::string& key) {
  if (!body.contains(key) || body.at(key).is_null()) return std::nullopt;
  if (!body.at(key).is_string()) wrongType(key, body.at(key), "a string");
  return body.at(key).get<std::string>();
}

std::optional<double> optNumber(const json& body, const std::string& key) {
  if (!body.contains(key) || body.at(key).is_null()) return std::nullopt;
  if (!body.at(key).is_number()) wrongType(key, body.at(key), "a number");
  return body.at(key).get<double>();
}

std::optional<int> optInteger(const json& body, const std::string& key) {
  if (!body.contains(key) || body.at(key).is_null()) return std::nullopt;
  const json& v = body.at(key);
  if (!v.is_number_integer() || v.get<long long>() < -2147483647LL ||
      v.get<long long>() > 2147483647LL)
    wrongType(key, v, "an integer");
  return static_cast<int>(v.get<long long>());
}

bool optBool(const json& body, const std::string& key) {
  if (!body.contains(key) || body.at(key).is_null()) return false;
  if (!body.at(key).is_boolean()) wrongType(key, body.at(key), "true or false");
  return body.at(key).get<bool>();
}

std::vector<std::string> optStrings(const json& body, const std::string& key) {
  std::vector<std::string> out;
  if (!body.contains(key) || body.at(key).is_null()) return out;
  const json& v = body.at(key);
  if (!v.is_array()) wrongType(key, v, "an array of strings");
  for (const auto& s : v) {
    if (!s.is_string()) wrongType(key, v, "an array of strings");
    out.push_back(s.get<std::string>());
  }
  return out;
}

LoadedRecipe requestRecipe(const json& body, const AppContext& ctx) {
  const bool hasRecipe = body.contains("recipe") && !body.at("recipe").is_null();
  const bool hasRef = body.contains("ref") && !body.at("ref").is_null();
  if (hasRecipe == hasRef)
    throw HttpError(400,
                    "recipe: give one of recipe (a recipe JSON v1 object) and ref (a reference "
                    "mix id such as mix4, recipe:N, design:N or design:N:K)",
                    {{"field", "recipe"}});
  if (hasRecipe) {
    const json& j = body.at("recipe");
    try {
      return parseRecipe(j, ctx.materials(), "request");
    } catch (const core::InputError& e) {
      throw core::InputError("recipe." + e.field(), e.value(), e.limit());
    }
  }
  const std::string ref = *optString(body, "ref");
  const std::vector<std::string> ids = referenceMixIds(ctx);
  if (std::find(ids.begin(), ids.end(), ref) != ids.end()) {
    const std::string path =
        (std::filesystem::path(ctx.dataDir()) / "mixes" / (ref + ".json")).string();
    LoadedRecipe r = parseRecipe(readJsonFile(path, "recipe"), ctx.materials(), path);
    return r;
  }
  std::optional<DbRef> dbRef;
  try {
    dbRef = looksLikeDbRef(ref) ? parseDbRef(ref) : std::nullopt;
  } catch (const core::UsageError& e) {
    throw core::InputError("ref", "\"" + ref + "\"", e.what());
  }
  if (!dbRef || (dbRef->kind != "recipe" && dbRef->kind != "design")) {
    std::string known;
    for (const auto& id : ids) known += (known.empty() ? "" : ", ") + id;
    throw core::InputError("ref", "\"" + ref + "\"",
                           "not a reference mix id (" + known +
                               ") nor a database recipe (recipe:N, design:N, design:N:K)");
  }
  auto db = openProjectDatabase(ctx, DbUse::Read);
  std::string source;
  json j;
  try {
    j = recipeJsonFromDb(*db, *dbRef, &source);
  } catch (const DatabaseError& e) {  // a row the request names that is not there
    throw core::InputError("ref", "\"" + ref + "\"", e.what());
  }
  LoadedRecipe r = parseRecipe(j, ctx.materials(), source);
  if (!j.contains("id")) r.recipe.id = dbRef->str();
  return r;
}

}  // namespace sccmix::app::serve

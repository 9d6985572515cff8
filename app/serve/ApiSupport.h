#pragma once
// What every API handler shares (docs/serve.md, "API"): JSON in and out, the mapping of
// sccmix's errors to HTTP statuses, the request's fields checked by the command line's own
// parser and checks (so that the API refuses what the CLI refuses, with its limits), and the
// recipe a request names (never a file path).
#include <httplib.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "AppContext.h"
#include "RecipeFile.h"
#include "TextTable.h"

namespace sccmix::app::serve {

class SimulationQueue;

/// What the handlers read: the context (its data loaded before the server starts, so that
/// handlers on several threads only read it) and the simulation queue.
struct ServeContext {
  const AppContext& app;
  SimulationQueue& queue;
};

/// An answer other than 200 with a JSON body: {"error": message, ...}.
class HttpError : public std::runtime_error {
 public:
  HttpError(int status, const std::string& message, nlohmann::ordered_json extra = {});
  int status() const { return status_; }
  const nlohmann::ordered_json& body() const { return body_; }

 private:
  int status_;
  nlohmann::ordered_json body_;
};

/// The handler that runs fn and maps what it throws: HttpError to its status; a bad input
/// (core::InputError, core::UsageError) to 400 with {"error", "field", "value", "limit"};
/// a missing database row to 404; an infeasible design to 422; a file error to 500 (a
/// file of the server's own: the data directory, the database); anything else to 500
/// "internal error". Never a 500 for a bad input.
httplib::Server::Handler api(std::function<void(const httplib::Request&, httplib::Response&)> fn);

void sendJson(httplib::Response& res, const nlohmann::ordered_json& j, int status = 200);
/// An attachment: text with its type and the file name the browser saves it as.
void sendDownload(httplib::Response& res, const std::string& text, const std::string& type,
                  const std::string& filename);

/// The request body as a JSON object (an empty body: {}); a syntax error is a 400 naming the
/// line and column.
nlohmann::json requestJson(const httplib::Request& req);

/// One field of a request and the command-line flag it stands for.
enum class FieldType { String, Number, Integer, Boolean, StringList };
struct Field {
  const char* key;   ///< the JSON key
  const char* flag;  ///< the flag, e.g. "--count"
  FieldType type;
};

/// The command-line arguments (`--flag=value`) of the body's fields; a key that is not in
/// `fields` or `passed` (read by the handler itself) is refused, naming the known keys; a
/// value of the wrong JSON type is refused.
std::vector<std::string> fieldArgs(const nlohmann::json& body, const std::vector<Field>& fields,
                                   const std::vector<std::string>& passed = {});

/// Parses `args` (the subcommand first, e.g. {"design", "--grade=60"}) with sccmix's own
/// command line (setupCommands, every check of every flag) without running anything; a value
/// it refuses is a 400 whose message names the request's field (the flag replaced by it).
void checkCommandLine(const std::vector<std::string>& args, const std::vector<Field>& fields);

/// Runs fn; an InputError of a flag, or a UsageError that names flags, is answered with the
/// request's field names instead (core's messages name the CLI's flags).
void withFieldNames(const std::vector<Field>& fields, const std::function<void()>& fn);

/// A TextTable as {"header": [...], "rows": [[...], ...]}: the CLI's cells, rounded as it
/// rounds them.
nlohmann::ordered_json tableJson(const TextTable& table);

std::optional<std::string> optString(const nlohmann::json& body, const std::string& key);
std::optional<double> optNumber(const nlohmann::json& body, const std::string& key);
std::optional<int> optInteger(const nlohmann::json& body, const std::string& key);
bool optBool(const nlohmann::json& body, const std::string& key);
std::vector<std::string> optStrings(const nlohmann::json& body, const std::string& key);

/// The recipe a request names: `recipe` (a recipe JSON v1 object) or `ref` (a reference mix
/// id such as "mix4", or a database id recipe:N, design:N or design:N:K). Never a file path.
LoadedRecipe requestRecipe(const nlohmann::json& body, const AppContext& ctx);
/// The keys requestRecipe reads.
inline const std::vector<std::string> kRecipeKeys = {"recipe", "ref"};

}  // namespace sccmix::app::serve

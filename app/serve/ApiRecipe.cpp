// The recipe page's API: the material library, the reference mixes, a recipe's evaluation
// (`recipe show`, `viscosity`, predicted flow times and classes, strength), its export
// (`export`: JSON, or the CSV batch ticket) and saving it in the project database.
#include <filesystem>

#include "DataFiles.h"
#include "Database.h"
#include "ExportCommand.h"
#include "JsonFile.h"
#include "MixOutput.h"
#include "RecipeCommand.h"
#include "StrengthModelFile.h"
#include "ViscosityCommand.h"
#include "core/BatchTicket.h"
#include "serve/Api.h"

namespace sccmix::app::serve {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

/// The flags of `sccmix viscosity` a request may give.
const std::vector<Field> kViscosityFields = {
    {"paste_viscosity_pa_s", "--paste-viscosity", FieldType::Number},
    {"order", "--order", FieldType::StringList},
    {"phi_max", "--phi-max", FieldType::Number},
    {"intrinsic_viscosity", "--intrinsic-viscosity", FieldType::Number},
};

/// The flags of `sccmix export` a request may give.
const std::vector<Field> kExportFields = {
    {"format", "--format", FieldType::String},
    {"batch_volume_m3", "--batch-volume", FieldType::Number},
    {"nominal", "--nominal", FieldType::Boolean},
};

/// The viscosity options of a request, checked as `sccmix viscosity` checks its flags.
ViscosityCommandOptions viscosityOptions(const json& body) {
  std::vector<std::string> args = {"viscosity", "request"};
  const auto flags = fieldArgs(body, kViscosityFields, kRecipeKeys);
  args.insert(args.end(), flags.begin(), flags.end());
  checkCommandLine(args, kViscosityFields);
  ViscosityCommandOptions o;
  o.paste_viscosity_pa_s = optNumber(body, "paste_viscosity_pa_s");
  o.order = optStrings(body, "order");
  o.phi_max = optNumber(body, "phi_max").value_or(o.phi_max);
  o.intrinsic_viscosity = optNumber(body, "intrinsic_viscosity").value_or(o.intrinsic_viscosity);
  return o;
}

ordered_json materialsJson(const AppContext& app) {
  ordered_json list = ordered_json::array();
  const core::MaterialLibrary& lib = app.materials();
  for (const auto& name : lib.names()) {
    const core::Material* m = lib.find(name);
    list.push_back({{"name", m->name},
                    {"kind", core::toString(m->kind)},
                    {"phase", m->phase},
                    {"density_kg_m3", m->density_kg_m3},
                    {"price_eur_per_kg", m->price_eur_per_kg},
                    {"co2_kg_per_kg", m->co2_kg_per_kg}});
  }
  return {{"materials", list}};
}

ordered_json mixesJson(const AppContext& app) {
  ordered_json list = ordered_json::array();
  for (const auto& id : referenceMixIds(app)) {
    const std::string path =
        (std::filesystem::path(app.dataDir()) / "mixes" / (id + ".json")).string();
    const json j = readJsonFile(path, "recipe");
    list.push_back({{"id", id}, {"name", j.value("name", id)}});
  }
  return {{"mixes", list}};
}

/// Everything the recipe page shows of a recipe.
ordered_json evaluateJson(const json& body, const AppContext& app) {
  const ViscosityCommandOptions vo = viscosityOptions(body);
  const LoadedRecipe loaded = requestRecipe(body, app);
  const core::RecipeSummary summary = core::computeRecipeSummary(loaded.recipe);
  std::optional<core::StrengthPrediction> strength;
  if (const core::StrengthModels* models = findStrengthModels(app))
    strength = core::predictStrength(*models, loaded.recipe);
  const core::ViscosityResult v = recipeViscosity(loaded.recipe, vo, app);
  auto db = openProjectDatabase(app, DbUse::Read);
  const core::CorrelationTable table = correlationTableFromDb(*db);
  const core::FlowTimePrediction p = core::predictFlowTimes(table, v.plastic_viscosity_pa_s);
  ordered_json j;
  j["recipe"] = ordered_json::parse(loaded.original.dump());
  j["summary"] = recipeShowJson(loaded, summary, strength);
  j["viscosity"] = viscosityJson(loaded.recipe, v, vo);
  j["predicted"] = predictionJson(p);
  j["classes"] = classesJson(classesFromPrediction(loadClassRules(app), p));
  j["warnings"] = loaded.warnings;
  return j;
}

void exportRecipe(const json& body, const AppContext& app, httplib::Response& res) {
  std::vector<std::string> args = {"export", "request"};
  const auto flags = fieldArgs(body, kExportFields, kRecipeKeys);
  args.insert(args.end(), flags.begin(), flags.end());
  checkCommandLine(args, kExportFields);
  const std::string format = optString(body, "format").value_or("json");
  const std::optional<double> volume = optNumber(body, "batch_volume_m3");
  SourcedRecipe r{requestRecipe(body, app), {}, {}};
  r.original = r.loaded.original;
  r.source = r.loaded.source;
  std::optional<core::BatchTicket> ticket;
  if (volume || format == "csv") {
    core::BatchOptions bo;
    bo.batch_volume_m3 = volume.value_or(1.0);
    bo.yield_correction = !optBool(body, "nominal");
    ticket = core::makeBatchTicket(r.loaded.recipe, bo);
  }
  const std::string name = r.loaded.recipe.id.empty() ? "recipe" : r.loaded.recipe.id;
  if (format == "csv") return sendDownload(res, batchTicketCsv(*ticket), "text/csv", name + ".csv");
  ordered_json j = exportRecipeJson(r, app);
  if (ticket) j["batch"] = batchTicketJson(*ticket);
  sendDownload(res, j.dump(2) + "\n", "application/json", name + ".json");
}

/// Stores a recipe as `db import` does; {"id": "recipe:N", "name"}.
ordered_json saveRecipe(const json& body, const AppContext& app) {
  for (const auto& [k, v] : body.items())
    if (k != "recipe" && k != "name")
      throw core::InputError(k, v.dump(), "unknown field (known: recipe, name)");
  if (!body.contains("recipe"))
    throw core::InputError("recipe", "missing", "a recipe JSON v1 object");
  const LoadedRecipe loaded = requestRecipe({{"recipe", body.at("recipe")}}, app);
  json stored = body.at("recipe");
  if (!stored.contains("schema")) stored["schema"] = kRecipeSchema;
  RecipeRecord rec;
  rec.name = optString(body, "name").value_or(loaded.recipe.name);
  if (rec.name.empty()) rec.name = "recipe";
  rec.source = "sccmix serve";
  rec.json = stored.dump();
  auto db = openProjectDatabase(app);
  const std::int64_t id = db->addRecipe(rec);
  return {{"id", "recipe:" + std::to_string(id)}, {"name", rec.name}};
}

}  // namespace

void addRecipeApi(httplib::Server& server, const ServeContext& ctx) {
  const AppContext& app = ctx.app;
  server.Get("/api/materials", api([&app](const httplib::Request&, httplib::Response& res) {
               sendJson(res, materialsJson(app));
             }));
  server.Get("/api/mixes", api([&app](const httplib::Request&, httplib::Response& res) {
               sendJson(res, mixesJson(app));
             }));
  server.Get(R"(/api/mixes/([A-Za-z0-9_-]+))",
             api([&app](const httplib::Request& req, httplib::Response& res) {
               const LoadedRecipe r = requestRecipe({{"ref", req.matches[1].str()}}, app);
               sendJson(res, ordered_json::parse(r.original.dump()));
             }));
  server.Post("/api/recipe/evaluate",
              api([&app](const httplib::Request& req, httplib::Response& res) {
                sendJson(res, evaluateJson(requestJson(req), app));
              }));
  server.Post("/api/viscosity", api([&app](const httplib::Request& req, httplib::Response& res) {
                const json body = requestJson(req);
                const ViscosityCommandOptions vo = viscosityOptions(body);
                const LoadedRecipe loaded = requestRecipe(body, app);
                sendJson(res,
                         viscosityJson(loaded.recipe, recipeViscosity(loaded.recipe, vo, app), vo));
              }));
  server.Post("/api/recipe/export",
              api([&app](const httplib::Request& req, httplib::Response& res) {
                exportRecipe(requestJson(req), app, res);
              }));
  server.Post("/api/recipes", api([&app](const httplib::Request& req, httplib::Response& res) {
                sendJson(res, saveRecipe(requestJson(req), app), 201);
              }));
}

}  // namespace sccmix::app::serve

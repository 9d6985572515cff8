// The design and mix-table pages' API: `design` and `mix-table` with their flags as fields,
// their JSON, and the CLI's tables (rounded as it prints them).
#include "DesignCommand.h"
#include "MixTableCommand.h"
#include "TextTable.h"
#include "core/Errors.h"
#include "serve/Api.h"

namespace sccmix::app::serve {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

const std::vector<Field> kDesignFields = {
    {"grade", "--grade", FieldType::String},
    {"strength_mpa", "--strength-mpa", FieldType::Number},
    {"class", "--class", FieldType::String},
    {"target_viscosity_pa_s", "--target-viscosity", FieldType::Number},
    {"target_t500_s", "--target-t500", FieldType::Number},
    {"count", "--count", FieldType::Integer},
    {"fibres_volume_fraction", "--fibres", FieldType::Number},
    {"objective", "--objective", FieldType::String},
    {"air_pct", "--air", FieldType::Number},
    {"tolerance_pct", "--tolerance", FieldType::Number},
};

const std::vector<Field> kMixTableFields = {
    {"grades", "--grades", FieldType::StringList},
    {"count", "--count", FieldType::Integer},
    {"objective", "--objective", FieldType::String},
    {"format", "--format", FieldType::String},
};

DesignCommandOptions designOptions(const json& body) {
  std::vector<std::string> args = {"design"};
  const auto flags = fieldArgs(body, kDesignFields);
  args.insert(args.end(), flags.begin(), flags.end());
  checkCommandLine(args, kDesignFields);
  DesignCommandOptions o;
  o.grade = optString(body, "grade").value_or("");
  o.strength_mpa = optNumber(body, "strength_mpa");
  o.strength_class = optString(body, "class").value_or("");
  o.target_viscosity_pa_s = optNumber(body, "target_viscosity_pa_s");
  o.target_t500_s = optNumber(body, "target_t500_s");
  o.count = optInteger(body, "count").value_or(o.count);
  o.fibres_volume_fraction = optNumber(body, "fibres_volume_fraction");
  o.objective = optString(body, "objective").value_or(o.objective);
  o.air_pct = optNumber(body, "air_pct").value_or(o.air_pct);
  o.tolerance_pct = optNumber(body, "tolerance_pct").value_or(o.tolerance_pct);
  return o;
}

/// `design --json` with the design stored, plus the CLI's table; an infeasible design is a
/// 422 with the binding constraint and the JSON.
void design(const json& body, const AppContext& app, httplib::Response& res) {
  const DesignCommandOptions o = designOptions(body);
  auto db = openProjectDatabase(app);
  DesignRun run;
  withFieldNames(kDesignFields, [&] { run = runDesignSearch(o, app, *db); });
  if (!run.result.feasible || run.result.mixes.empty())
    throw HttpError(422, infeasibleMessage(run.result, run.request), {{"design", run.json}});
  Database::Transaction tx(*db);
  const std::int64_t id = storeDesign(*db, run.request, run.inputs, run.json);
  tx.commit();
  ordered_json out = withDesignId(id, run.json);
  out["table"] = tableJson(designTable(run.result));
  if (static_cast<int>(run.result.mixes.size()) < run.result.requested)
    out["warnings"] = {"found " + std::to_string(run.result.mixes.size()) +
                       " distinct mixes of the " + std::to_string(run.result.requested) +
                       " asked for: " + run.result.info};
  sendJson(res, out);
}

/// `mix-table --format json` (or csv), each grade with the CLI's table; the grades that are
/// infeasible are listed in `failures`.
void mixTable(const json& body, const AppContext& app, httplib::Response& res) {
  std::vector<std::string> args = {"mix-table"};
  const auto flags = fieldArgs(body, kMixTableFields);
  args.insert(args.end(), flags.begin(), flags.end());
  checkCommandLine(args, kMixTableFields);
  MixTableCommandOptions o;
  if (body.contains("grades")) o.grades = optStrings(body, "grades");
  o.count = optInteger(body, "count").value_or(o.count);
  o.objective = optString(body, "objective").value_or(o.objective);
  const std::string format = optString(body, "format").value_or("json");
  auto db = openProjectDatabase(app, DbUse::Read);
  MixTableRun mt;
  withFieldNames(kMixTableFields, [&] { mt = runMixTableSearch(o, app, *db); });
  if (format == "csv")
    return sendDownload(res, mixTableCsv(mt.grades), "text/csv", "mix-table.csv");
  ordered_json j = mixTableJson(mt, o);
  if (format == "json") {
    for (std::size_t g = 0; g < mt.grades.size(); ++g) {
      const core::Grade& grade = mt.grades[g].request.grade;
      j["grades"][g]["water_to_binder_grade"] = grade.water_to_binder;
      j["grades"][g]["superplasticiser_to_water_grade"] = grade.superplasticiser_to_water;
      j["grades"][g]["reference_mix"] = grade.reference_mix;
      j["grades"][g]["strength_class"] =
          grade.strength_class ? ordered_json(*grade.strength_class) : ordered_json();
      j["grades"][g]["table"] = tableJson(designTable(mt.grades[g].result));
    }
    j["failures"] = mt.failures;
    return sendJson(res, j);
  }
  // markdown and text: the CLI's own tables
  std::string text;
  for (const auto& run : mt.grades) {
    const TextTable t = designTable(run.result);
    text += (format == "markdown" ? "### Grade " : "Grade ") + run.request.grade.id + "\n\n" +
            (format == "markdown" ? t.markdown() : t.str()) + "\n";
  }
  sendDownload(res, text, format == "markdown" ? "text/markdown" : "text/plain",
               format == "markdown" ? "mix-table.md" : "mix-table.txt");
}

}  // namespace

void addDesignApi(httplib::Server& server, const ServeContext& ctx) {
  const AppContext& app = ctx.app;
  server.Post("/api/design", api([&app](const httplib::Request& req, httplib::Response& res) {
                design(requestJson(req), app, res);
              }));
  server.Post("/api/mix-table", api([&app](const httplib::Request& req, httplib::Response& res) {
                mixTable(requestJson(req), app, res);
              }));
}

}  // namespace sccmix::app::serve

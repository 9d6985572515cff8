// The simulations page's API: a slump-flow, J-ring or L-box run of a recipe queued
// (SimulationQueue: one at a time, a bounded queue), its progress, its cancelling, and the
// runs of the project database.
#include "DbCommand.h"
#include "serve/Api.h"
#include "serve/SimulationQueue.h"

namespace sccmix::app::serve {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

/// The flags of `sccmix simulate SCENE` a request may give; which scene takes which is the
/// CLI's to say (a flag another scene does not take is refused as the CLI refuses it). No
/// flag that names a file (--csv, --vtk, --checkpoint-dir) is among them.
const std::vector<Field> kSimulationFields = {
    {"particles", "--particles", FieldType::Integer},
    {"spacing_mm", "--spacing-mm", FieldType::Number},
    {"until_s", "--until", FieldType::Number},
    {"tau_y_pa", "--tau-y", FieldType::Number},
    {"spread_mm", "--spread-mm", FieldType::Number},
    {"recipe_tau_y", "--recipe-tau-y", FieldType::Boolean},
    {"friction_n_s_m", "--friction", FieldType::Number},
    {"friction_layer_mm", "--friction-layer-mm", FieldType::Number},
    {"seed", "--seed", FieldType::Integer},
    {"generation", "--generation", FieldType::String},
    {"inverted", "--inverted", FieldType::Boolean},
    {"bars", "--bars", FieldType::Integer},
    {"bar_diameter_mm", "--bar-diameter-mm", FieldType::Number},
    {"slump_spread_mm", "--slump-spread-mm", FieldType::Number},
    {"gate_speed_m_s", "--gate-speed", FieldType::Number},
};

std::int64_t jobId(const httplib::Request& req) {
  try {
    return std::stoll(req.matches[1].str());
  } catch (const std::exception&) {
    throw HttpError(404, "no simulation " + req.matches[1].str());
  }
}

ordered_json start(const json& body, const ServeContext& ctx, httplib::Response& res) {
  const std::string scene = optString(body, "scene").value_or("");
  if (scene != "slump" && scene != "jring" && scene != "lbox")
    throw core::InputError("scene", body.contains("scene") ? body.at("scene").dump() : "missing",
                           "one of slump, jring, lbox");
  std::vector<std::string> passed = kRecipeKeys;
  passed.push_back("scene");
  const std::vector<std::string> flags = fieldArgs(body, kSimulationFields, passed);
  std::vector<std::string> args = {"simulate", scene, "request"};
  args.insert(args.end(), flags.begin(), flags.end());
  checkCommandLine(args, kSimulationFields);
  const LoadedRecipe loaded = requestRecipe(body, ctx.app);
  json recipe = loaded.original;
  if (!recipe.contains("id")) recipe["id"] = loaded.recipe.id;

  SimulationJob job;
  job.scene = scene;
  job.recipe = recipe["id"].is_string() ? recipe["id"].get<std::string>() : loaded.recipe.id;
  job.recipe_json = recipe.dump(2) + "\n";
  job.args = flags;
  job.end_time_s = optNumber(body, "until_s");
  const auto id = ctx.queue.submit(job);
  if (!id) {
    res.set_header("Retry-After", "60");
    throw HttpError(429, "the simulation queue is full: " + std::to_string(ctx.queue.maxQueued()) +
                             " runs wait for the running one (at most " +
                             std::to_string(ctx.queue.maxQueued()) +
                             ", --max-queued); wait for one to finish or cancel one");
  }
  return ctx.queue.job(*id)->json(false);
}

}  // namespace

void addSimulationApi(httplib::Server& server, const ServeContext& ctx) {
  const ServeContext* c = &ctx;
  server.Post("/api/simulations", api([c](const httplib::Request& req, httplib::Response& res) {
                const ordered_json j = start(requestJson(req), *c, res);
                sendJson(res, j, 202);
              }));
  server.Get("/api/simulations", api([c](const httplib::Request&, httplib::Response& res) {
               ordered_json jobs = ordered_json::array();
               for (const auto& j : c->queue.jobs()) jobs.push_back(j.json(false));
               auto db = openProjectDatabase(c->app, DbUse::Read);
               sendJson(res, {{"jobs", jobs},
                              {"max_queued", c->queue.maxQueued()},
                              {"runs", dbListRows(*db, "run")}});
             }));
  server.Get(R"(/api/simulations/(\d+))",
             api([c](const httplib::Request& req, httplib::Response& res) {
               const auto job = c->queue.job(jobId(req));
               if (!job) throw HttpError(404, "no simulation " + req.matches[1].str());
               sendJson(res, job->json(true));
             }));
  server.Post(R"(/api/simulations/(\d+)/cancel)",
              api([c](const httplib::Request& req, httplib::Response& res) {
                const std::int64_t id = jobId(req);
                if (!c->queue.job(id))
                  throw HttpError(404, "no simulation " + req.matches[1].str());
                if (!c->queue.cancel(id))
                  throw HttpError(409, "simulation " + std::to_string(id) + " is over");
                sendJson(res, c->queue.job(id)->json(false));
              }));
}

}  // namespace sccmix::app::serve

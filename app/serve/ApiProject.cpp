// The project page's API: the project database's recipes, designs, runs and correlation
// tables (`db list`, `db show`, `db export`), deleting them, and the report of one
// (`report`, whose charts the simulations page shows).
#include "DbCommand.h"
#include "ReportCommand.h"
#include "serve/Api.h"

namespace sccmix::app::serve {

using nlohmann::ordered_json;

namespace {

const char* kKinds = "(recipe|design|run|table)";

std::int64_t rowId(const std::string& digits) {
  try {
    return std::stoll(digits);
  } catch (const std::exception&) {
    throw HttpError(404, "no such row: " + digits);
  }
}

DbRef refOf(const httplib::Request& req) {
  DbRef r{req.matches[1].str(), rowId(req.matches[2].str()), "", std::nullopt};
  if (req.matches.size() > 3 && req.matches[3].matched && req.matches[3].length() > 0)
    r.mix = static_cast<int>(rowId(req.matches[3].str()));
  return r;
}

bool exists(const Database& db, const std::string& table, std::int64_t id) {
  Statement s = db.prepare("SELECT 1 FROM " + table + " WHERE id = ?1");
  s.bind(1, id);
  return s.step();
}

/// Deletes a row: a design with its mixes (recipes), a recipe that is no design's mix, a run,
/// a table that is not the default one.
void deleteRow(Database& db, const DbRef& ref) {
  const std::string table = ref.kind == "recipe"   ? "recipes"
                            : ref.kind == "design" ? "designs"
                            : ref.kind == "run"    ? "simulation_runs"
                                                   : "correlation_tables";
  if (!exists(db, table, ref.id))
    throw HttpError(404, "database " + db.path() + ": no " + ref.str());
  if (ref.kind == "recipe") {
    Statement s = db.prepare("SELECT design_id, rank FROM design_mixes WHERE recipe_id = ?1");
    s.bind(1, ref.id);
    if (s.step())
      throw HttpError(409, ref.str() + " is mix " + std::to_string(s.columnInt(1)) + " of design:" +
                               std::to_string(s.columnInt(0)) + "; delete the design instead");
  }
  if (ref.kind == "table") {
    const auto t = db.correlationTable(ref.id);
    const auto def = db.defaultCorrelationTable();
    if (def && def->name == t->name)
      throw HttpError(409, ref.str() + " (" + t->name +
                               ") is the table predictions use; make another the default first "
                               "(sccmix db import FILE --kind table --default)");
    db.deleteCorrelationTable(t->name);
    return;
  }
  db.transaction([&] {
    if (ref.kind == "design") {
      Statement mixes = db.prepare(
          "DELETE FROM recipes WHERE id IN (SELECT recipe_id FROM design_mixes WHERE design_id = "
          "?1)");
      mixes.bind(1, ref.id);
      mixes.run();
    }
    Statement s = db.prepare("DELETE FROM " + table + " WHERE id = ?1");
    s.bind(1, ref.id);
    s.run();
  });
}

}  // namespace

void addProjectApi(httplib::Server& server, const ServeContext& ctx) {
  const AppContext& app = ctx.app;
  server.Get("/api/project", api([&app](const httplib::Request&, httplib::Response& res) {
               auto db = openProjectDatabase(app, DbUse::Read);
               const auto c = db->counts();
               sendJson(res, {{"database", db->path()},
                              {"schema_version", db->schemaVersion()},
                              {"counts",
                               {{"recipes", c.recipes},
                                {"designs", c.designs},
                                {"runs", c.runs},
                                {"tables", c.tables},
                                {"materials", c.materials}}}});
             }));
  server.Get(R"(/api/project/(recipe|design|run|table)s)",
             api([&app](const httplib::Request& req, httplib::Response& res) {
               auto db = openProjectDatabase(app, DbUse::Read);
               const std::string kind = req.matches[1].str();
               sendJson(res, {{kind + "s", dbListRows(*db, kind)}});
             }));
  const std::string one = std::string("/api/project/") + kKinds + R"(/(\d+)(?:/(\d+))?)";
  server.Get(one, api([&app](const httplib::Request& req, httplib::Response& res) {
               auto db = openProjectDatabase(app, DbUse::Read);
               sendJson(res, recordJson(*db, refOf(req)));
             }));
  server.Get(one + "/export", api([&app](const httplib::Request& req, httplib::Response& res) {
               auto db = openProjectDatabase(app, DbUse::Read);
               const DbRef ref = refOf(req);
               std::string name = ref.str();
               for (char& ch : name)
                 if (ch == ':') ch = '-';
               sendDownload(res, recordJson(*db, ref).dump(2) + "\n", "application/json",
                            name + ".json");
             }));
  server.Delete(one, api([&app](const httplib::Request& req, httplib::Response& res) {
                  const DbRef ref = refOf(req);
                  if (ref.mix) throw HttpError(400, "delete the design, not one of its mixes");
                  auto db = openProjectDatabase(app);
                  deleteRow(*db, ref);
                  sendJson(res, {{"deleted", ref.str()}});
                }));
  // The report of a row (`sccmix report ID`): its charts, as the CLI writes them.
  server.Get(R"(/api/report/(recipe|design|run)/(\d+)(?:/(\d+))?)",
             api([&app](const httplib::Request& req, httplib::Response& res) {
               ReportCommandOptions o;
               o.items = {refOf(req).str()};  // built of the matched kind and digits only
               o.html = "report.html";
               res.set_header("Content-Security-Policy",
                              "default-src 'none'; style-src 'unsafe-inline'; script-src "
                              "'unsafe-inline'; img-src data:");
               res.set_content(reportHtml(o, app), "text/html; charset=utf-8");
             }));
}

}  // namespace sccmix::app::serve

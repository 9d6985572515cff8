#include "ReportCommand.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "DataFiles.h"
#include "Database.h"
#include "DbCommand.h"
#include "JsonFile.h"
#include "RecipeFile.h"
#include "StrengthModelFile.h"
#include "core/Errors.h"
#include "report/Html.h"
#include "report/ReportSections.h"

#ifndef SCCMIX_VERSION
#define SCCMIX_VERSION "0.0.0"
#endif

namespace sccmix::app {

namespace fs = std::filesystem;
using nlohmann::json;
using report::HtmlDocument;
using report::MixFigures;
using report::ReportContext;

namespace {

double pasteModelRms(const AppContext& ctx) {
  const fs::path p = fs::path(ctx.dataDir()) / "paste_model.json";
  if (!fs::exists(p)) return 0;
  const json j = readJsonFile(p.string(), "paste model");
  const json v = j.value("rms_relative_error", json());
  return v.is_number() ? v.get<double>() : 0.0;
}

bool estimatedPaste(const json& mix) {
  return mix.value("paste_viscosity_source", std::string()).rfind("model:", 0) == 0;
}

/// A design's mixes (recipe v1 with the design keys) as figures.
std::vector<MixFigures> designMixes(const json& results, const std::string& source,
                                    const ReportContext& rc) {
  std::vector<MixFigures> out;
  int k = 1;
  for (const auto& m : results.value("mixes", json::array())) {
    const std::string where = source + " mix " + std::to_string(k);
    const LoadedRecipe r = parseRecipe(m, rc.app->materials(), where);
    out.push_back(
        report::mixFigures(r.recipe, "mix " + std::to_string(k++), estimatedPaste(m), rc));
  }
  return out;
}

std::optional<double> targetMean(const json& results) {
  if (!results.contains("strength_target")) return std::nullopt;
  return results.at("strength_target").value("target_mean_cube_strength_mpa", 0.0);
}

void designItem(HtmlDocument& doc, const json& design, const std::string& ref,
                const std::string& created, const std::string& id, const ReportContext& rc) {
  const json res = design.value("results", json::object());
  doc.heading(2, "Design " + ref + ": grade " + res.value("grade", std::string("?")));
  report::designHeader(doc, design, ref, created);
  const auto mixes = designMixes(res, ref, rc);
  if (mixes.empty()) {
    doc.note("The design holds no mixes (infeasible: " + res.value("info", std::string()) + ").");
    return;
  }
  report::mixesSection(doc, mixes, id, rc, targetMean(res));
}

void recipeItem(HtmlDocument& doc, const json& original, const LoadedRecipe& r,
                const std::string& ref, const std::string& id, const ReportContext& rc) {
  doc.heading(2, "Recipe " + ref + ": " + r.recipe.name);
  const json prov = original.value("provenance", json::object());
  doc.note("Source: " + r.source +
           (prov.contains("method") ? "; made by " + prov.value("method", std::string()) : "") +
           (prov.contains("tool") ? " (" + prov.value("tool", std::string()) + ")" : "") + ".");
  std::vector<MixFigures> one = {report::mixFigures(
      r.recipe, r.recipe.id.empty() ? ref : r.recipe.id, estimatedPaste(original), rc)};
  report::mixesSection(doc, one, id, rc);
}

void mixTableItem(HtmlDocument& doc, const json& table, const std::string& path,
                  const std::string& id, const ReportContext& rc) {
  doc.heading(2, "Mix table " + path);
  doc.note("Written by `sccmix mix-table --format json`; every grade below is a design search of " +
           std::to_string(table.value("count", 0)) + " mixes.");
  int g = 0;
  for (const auto& grade : table.value("grades", json::array())) {
    if (g > 0) doc.pageBreak();
    const std::string gid = grade.value("grade", std::string("?"));
    doc.heading(2, "Grade " + gid);
    json design = {
        {"results", grade},
        {"inputs", grade.value("mixes", json::array()).empty()
                       ? json::object()
                       : grade["mixes"][0]["provenance"].value("inputs", json::object())}};
    report::designHeader(doc, design, "grade " + gid, "by mix-table");
    const auto mixes = designMixes(grade, path + " grade " + gid, rc);
    if (!mixes.empty())
      report::mixesSection(doc, mixes, id + "-g" + std::to_string(g), rc, targetMean(grade));
    ++g;
  }
}

/// One item into the document.
void addItem(HtmlDocument& doc, const std::string& item, const std::string& id, Database& db,
             const ReportContext& rc) {
  const auto ref = looksLikeDbRef(item) ? parseDbRef(item) : std::nullopt;
  if (ref && ref->kind == "design" && !ref->mix) {
    const auto d = db.design(ref->id);
    if (!d) throw DatabaseError("database " + db.path() + ": no " + ref->str());
    const json design = {{"inputs", json::parse(d->inputs_json)},
                         {"results", json::parse(d->results_json)}};
    designItem(doc, design, ref->str(), d->created_utc, id, rc);
    return;
  }
  if (ref && ref->kind == "run") {
    const auto run = db.simulationRun(ref->id);
    if (!run) throw DatabaseError("database " + db.path() + ": no " + ref->str());
    doc.heading(2, "Simulation " + ref->str() + ": " + run->scene);
    report::runSection(doc, *run, id, rc);
    return;
  }
  if (ref && ref->kind != "recipe" && ref->kind != "design")
    throw core::UsageError(item + ": a report takes recipes, designs and runs (not " + ref->kind +
                           ")");
  if (ref) {
    std::string source;
    const json rj = recipeJsonFromDb(db, *ref, &source);
    LoadedRecipe r = parseRecipe(rj, rc.app->materials(), source);
    r.source = source;
    recipeItem(doc, rj, r, ref->str(), id, rc);
    return;
  }
  const std::string path = resolveRecipePath(item, *rc.app);
  const json j = readJsonFile(path, "report item");
  if (j.is_object() && j.contains("grades") && j.at("grades").is_array())
    return mixTableItem(doc, j, path, id, rc);
  if (j.is_object() && j.contains("mixes") && j.at("mixes").is_array()) {
    designItem(doc,
               {{"inputs", j.value("mixes", json::array()).empty()
                               ? json::object()
                               : j["mixes"][0]["provenance"].value("inputs", json::object())},
                {"results", j}},
               path, "(file)", id, rc);
    return;
  }
  LoadedRecipe r = parseRecipe(j, rc.app->materials(), path);
  r.source = path;
  recipeItem(doc, j, r, item, id, rc);
}

}  // namespace

std::string reportHtml(const ReportCommandOptions& o, const AppContext& ctx) {
  if (o.items.empty()) throw core::UsageError("report: give at least one ITEM");
  auto db = openProjectDatabase(ctx);
  ReportContext rc;
  rc.app = &ctx;
  rc.flow = &loadFlowSource(o.flow, ctx, *db);
  rc.strength = findStrengthModels(ctx);
  rc.rules = loadClassRules(ctx);
  rc.paste_model_rms = pasteModelRms(ctx);
  rc.version = std::string("sccmix ") + SCCMIX_VERSION;
  std::string items;
  for (const auto& i : o.items) items += (items.empty() ? "" : " ") + i;
  HtmlDocument doc(o.title.empty() ? "sccmix report: " + items : o.title);
  for (size_t k = 0; k < o.items.size(); ++k) {
    if (k > 0) doc.pageBreak();
    addItem(doc, o.items[k], "item" + std::to_string(k + 1), *db, rc);
  }
  const std::string footer = "Written by `sccmix report " + items + " --html " +
                             fs::path(o.html).filename().string() + "` (" + rc.version +
                             "), data from " + ctx.dataDir() + " and the project database " +
                             fs::path(db->path()).filename().string() + ".";
  return doc.str(footer);
}

void runReport(const ReportCommandOptions& o, const AppContext& ctx) {
  const std::string html = reportHtml(o, ctx);
  writeFileAtomically(o.html, html);
  if (!ctx.options().quiet) std::cerr << "sccmix: report written to " << o.html << "\n";
}

void setupReportCommand(CLI::App& parent, AppContext& ctx) {
  auto o = std::make_shared<ReportCommandOptions>();
  auto* cmd = parent.add_subcommand(
      "report",
      "One self-contained HTML report (inline SVG, A4) of recipes, designs, runs or a mix table");
  cmd->add_option("ITEM", o->items,
                  "design:N, design:N:K, recipe:N, run:N, mixN, a recipe file, a `design --json` "
                  "or `mix-table --format json` file")
      ->required();
  cmd->add_option("--html", o->html, "The HTML file to write")->required();
  cmd->add_option("--title", o->title, "The report's title (default: the items)");
  addFlowSourceOptions(*cmd, o->flow);
  cmd->callback([o, &ctx] { runReport(*o, ctx); });
}

}  // namespace sccmix::app

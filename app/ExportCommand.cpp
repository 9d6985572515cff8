#include "ExportCommand.h"

#include <ctime>
#include <iostream>
#include <memory>

#include "DbCommand.h"
#include "JsonFile.h"
#include "TextTable.h"
#include "Warnings.h"
#include "core/Errors.h"
#include "core/Viscosity.h"

#ifndef SCCMIX_VERSION
#define SCCMIX_VERSION "0.0.0"
#endif

namespace sccmix::app {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

std::string nowUtc() {
  std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

bool isPlainInteger(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

SourcedRecipe loadRecipeOrDbRef(const std::string& idOrPath, const AppContext& ctx) {
  SourcedRecipe out;
  if (looksLikeDbRef(idOrPath) || isPlainInteger(idOrPath)) {
    const auto ref = parseDbRef(idOrPath);
    if (!ref) throw core::UsageError(idOrPath + ": not a database id or recipe");
    auto db = openProjectDatabase(ctx, DbUse::Read);
    out.original = recipeJsonFromDb(*db, *ref, &out.source);
    try {
      out.loaded = parseRecipe(out.original, ctx.materials(), out.source);
    } catch (const core::InputError& e) {
      throw core::InputError(out.source + ": " + e.field(), e.value(), e.limit());
    }
    return out;
  }
  const std::string path = resolveRecipePath(idOrPath, ctx);
  out.original = readJsonFile(path, "recipe");
  out.source = path;
  try {
    out.loaded = parseRecipe(out.original, ctx.materials(), path);
  } catch (const core::InputError& e) {
    throw core::InputError("recipe " + path + ": " + e.field(), e.value(), e.limit());
  }
  return out;
}

ordered_json exportRecipeJson(const SourcedRecipe& r, const AppContext& ctx) {
  // Canonical recipe v1, schema, id and name first.
  const json canonical = recipeToJson(r.loaded.recipe);
  ordered_json j;
  for (const char* key : {"schema", "id", "name"})
    if (canonical.contains(key)) j[key] = canonical.at(key);
  for (const auto& [k, v] : canonical.items())
    if (!j.contains(k)) j[k] = ordered_json::parse(v.dump());
  // Informative keys of the original that the canonical form drops.
  for (const char* key : {"water_to_binder", "max_aggregate_mm", "grade", "lab"})
    if (r.original.contains(key) && !j.contains(key))
      j[key] = ordered_json::parse(r.original.at(key).dump());

  ordered_json prov;
  const json old = r.original.value("provenance", json::object());
  prov["tool"] = std::string("sccmix ") + SCCMIX_VERSION;
  prov["exported_utc"] = nowUtc();
  prov["source"] = r.source;
  prov["method"] = old.value("method", std::string("given"));
  prov["target"] =
      old.contains("target") ? ordered_json::parse(old.at("target").dump()) : ordered_json();
  prov["inputs"] = old.contains("inputs") ? ordered_json::parse(old.at("inputs").dump())
                                          : ordered_json::object();
  for (const auto& [k, v] : old.items())
    if (!prov.contains(k)) prov[k] = ordered_json::parse(v.dump());
  j["provenance"] = prov;

  core::ViscosityOptions vo;
  vo.paste_model = ctx.pasteModel();
  const core::ViscosityResult v = core::estimateViscosity(r.loaded.recipe, vo);
  j["viscosity"] = {
      {"paste_viscosity_pa_s", v.paste_viscosity_pa_s},
      {"paste_viscosity_source", v.paste_viscosity_source},
      {"plastic_viscosity_without_fibres_pa_s", v.plastic_viscosity_without_fibres_pa_s},
      {"plastic_viscosity_pa_s", v.plastic_viscosity_pa_s}};
  return j;
}

ordered_json batchTicketJson(const core::BatchTicket& t) {
  ordered_json j;
  j["batch_volume_m3"] = t.batch_volume_m3;
  j["recipe_volume_m3"] = t.recipe_volume_m3;
  j["yield_corrected"] = t.yield_corrected;
  j["scale"] = t.scale;
  j["yield_m3"] = t.yield_m3;
  ordered_json lines = ordered_json::array();
  for (const auto& l : t.lines)
    lines.push_back({{"ingredient", l.ingredient},
                     {"unit", l.unit},
                     {"amount", l.amount},
                     {"kg_per_m3", l.kg_per_m3}});
  j["lines"] = lines;
  j["total_mass_kg"] = t.total_mass_kg;
  return j;
}

std::string batchTicketCsv(const core::BatchTicket& t) {
  TextTable csv({"ingredient", "unit", "amount"});
  for (const auto& l : t.lines) csv.addRow({l.ingredient, l.unit, fixed(l.amount, 3)});
  return csv.csv();
}

void setupExportCommand(CLI::App& parent, AppContext& ctx) {
  auto opt = std::make_shared<ExportCommandOptions>();
  auto* cmd = parent.add_subcommand(
      "export", "Export a recipe (JSON v1 + provenance) or a batch ticket (CSV)");
  cmd->add_option(
         "RECIPE", opt->recipe,
         "Database id (recipe:N, design:N[:K]), reference mix id (mix1 ... mix8) or recipe file")
      ->required();
  cmd->add_option("--format", opt->format,
                  "json (recipe) or csv (batch ticket: ingredient,unit,amount)")
      ->capture_default_str()
      ->check(CLI::IsMember({"json", "csv"}));
  cmd->add_option(
      "--batch-volume", opt->batch_volume_m3,
      "Batch volume in m3, 0.001 (a 1 l trial batch) to 100 (e.g. 0.014 for an L-box trial, "
      "6 for a truck; csv default 1)");
  cmd->add_flag(
      "--nominal", opt->nominal,
      "Batch = kg/m3 x volume (default: yield-corrected, so the batch makes exactly that volume)");
  cmd->add_option("--out", opt->out, "Output file (written atomically; default: stdout)");
  cmd->callback([opt, &ctx] { runExport(*opt, ctx); });
}

void runExport(const ExportCommandOptions& o, const AppContext& ctx) {
  const SourcedRecipe r = loadRecipeOrDbRef(o.recipe, ctx);
  printWarnings(ctx, r.loaded.warnings);
  std::optional<core::BatchTicket> ticket;
  if (o.batch_volume_m3 || o.format == "csv") {
    core::BatchOptions bo;
    bo.batch_volume_m3 = o.batch_volume_m3.value_or(1.0);
    bo.yield_correction = !o.nominal;
    ticket = core::makeBatchTicket(r.loaded.recipe, bo);
  }
  std::string text;
  if (o.format == "csv") {
    text = batchTicketCsv(*ticket);
  } else {
    ordered_json j = exportRecipeJson(r, ctx);
    if (ticket) j["batch"] = batchTicketJson(*ticket);
    text = j.dump(2) + "\n";
  }
  if (o.out.empty())
    std::cout << text;
  else
    writeFileAtomically(o.out, text);
}

}  // namespace sccmix::app

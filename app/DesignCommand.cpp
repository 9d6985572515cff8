#include "DesignCommand.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "DataFiles.h"
#include "JsonFile.h"
#include "MixOutput.h"
#include "OptionChecks.h"
#include "RecipeFile.h"
#include "Warnings.h"
#include "core/Errors.h"

namespace sccmix::app {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

core::DesignRequest makeDesignRequest(const DesignCommandOptions& o, const AppContext& ctx,
                                      const Database& db) {
  core::DesignRequest rq;
  rq.grade = core::findGrade(loadGrades(ctx), o.grade);
  rq.materials = ctx.materials();
  if (!rq.grade.reference_mix.empty()) rq.reference_mix = loadRecipe(rq.grade.reference_mix, ctx);
  rq.target_viscosity_pa_s = o.target_viscosity_pa_s;
  rq.fibres_volume_fraction = o.fibres_volume_fraction;
  if (o.count < 1) throw core::InputError("--count", std::to_string(o.count), "must be >= 1");
  rq.count = o.count;
  rq.objective = core::designObjectiveFromString(o.objective);
  rq.air_content = o.air_pct / 100.0;
  rq.tolerance = o.tolerance_pct / 100.0;
  rq.paste_model = ctx.pasteModel();
  rq.correlation = correlationTableFromDb(db);
  rq.classes = loadClassRules(ctx);
  return rq;
}

ordered_json designInputsJson(const DesignCommandOptions& o, const core::DesignRequest& rq) {
  ordered_json j;
  j["grade"] = rq.grade.id;
  j["grade_query"] = o.grade;
  j["target_viscosity_pa_s"] =
      o.target_viscosity_pa_s ? ordered_json(*o.target_viscosity_pa_s) : ordered_json();
  j["count"] = o.count;
  j["fibres_volume_fraction"] =
      o.fibres_volume_fraction ? ordered_json(*o.fibres_volume_fraction) : ordered_json();
  j["objective"] = o.objective;
  j["air_pct"] = o.air_pct;
  j["tolerance_pct"] = o.tolerance_pct;
  j["reference_mix"] = rq.grade.reference_mix;
  j["correlation_table"] = rq.correlation ? rq.correlation->name : std::string();
  return j;
}

ordered_json designedMixJson(const core::DesignedMix& m, const core::DesignRequest& rq, int rank,
                             const ordered_json& inputs) {
  core::Recipe recipe = m.recipe;
  recipe.id = "grade" + rq.grade.id + "_mix" + std::to_string(rank);
  recipe.name = "Grade " + rq.grade.id + " mix " + std::to_string(rank) + " (" + m.objective + ")";
  recipe.cube_strength_mpa = rq.grade.cube_strength_mpa;
  const ordered_json target = {{"plastic_viscosity_without_fibres_pa_s", m.target_viscosity_pa_s},
                               {"tolerance_pct", rq.tolerance * 100}};
  ordered_json j = recipeJsonWithProvenance(recipe, "design-search:" + m.objective, target, inputs);
  ordered_json kg = ordered_json::object();
  for (const auto& [n, v] : m.kg_per_m3) kg[n] = v;
  j["kg_per_m3"] = kg;
  j["grade"] = rq.grade.id;
  j["volume_m3"] = m.volume_m3;
  j["water_to_binder"] = m.water_to_binder;
  j["water_to_cement"] = m.water_to_cement;
  j["superplasticiser_to_water"] = m.superplasticiser_to_water;
  j["paste_to_solids"] = m.paste_to_solids;
  j["paste_viscosity_pa_s"] = m.paste_viscosity_pa_s;
  j["paste_viscosity_source"] = m.paste_viscosity_source;
  j["plastic_viscosity_without_fibres_pa_s"] = m.plastic_viscosity_without_fibres_pa_s;
  j["plastic_viscosity_pa_s"] = m.plastic_viscosity_pa_s;
  j["target_viscosity_pa_s"] = m.target_viscosity_pa_s;
  j["error_pct"] = m.error_pct;
  j["cost_eur_m3"] = m.cost_eur_m3;
  j["co2_kg_m3"] = m.co2_kg_m3;
  j["objective"] = m.objective;
  j["objective_value"] = m.objective_value;
  j["min_distance_to_others"] = m.min_distance_to_others;
  j["predicted"] = predictionJson(m.predicted);
  j["classes"] = classesJson(m.classes);
  return j;
}

ordered_json designResultJson(const core::DesignResult& r, const core::DesignRequest& rq,
                              const ordered_json& inputs) {
  ordered_json j;
  j["grade"] = rq.grade.id;
  j["cube_strength_mpa"] = rq.grade.cube_strength_mpa;
  j["objective"] = core::toString(rq.objective);
  j["target_viscosity_pa_s"] = rq.target_viscosity_pa_s.value_or(rq.grade.target_viscosity_pa_s);
  j["target_reason"] =
      rq.target_viscosity_pa_s ? std::string("--target-viscosity") : rq.grade.target_reason;
  j["requested"] = r.requested;
  j["feasible"] = r.feasible;
  j["info"] = r.info;
  j["distance_definition"] = r.distance_definition;
  j["min_pairwise_distance"] = r.min_pairwise_distance;
  j["local_solves"] = r.local_solves;
  j["evaluations"] = r.evaluations;
  ordered_json mixes = ordered_json::array();
  int k = 1;
  for (const auto& m : r.mixes) mixes.push_back(designedMixJson(m, rq, k++, inputs));
  j["mixes"] = mixes;
  if (!r.feasible) {
    ordered_json b = ordered_json::array();
    for (const auto& c : r.binding)
      b.push_back({{"name", c.name},
                   {"value", c.value},
                   {"limit", c.limit},
                   {"violation", c.violation},
                   {"message", c.message}});
    j["binding"] = b;
  }
  return j;
}

TextTable designTable(const core::DesignResult& r) {
  std::vector<std::string> header = {"quantity"};
  for (size_t k = 0; k < r.mixes.size(); ++k) header.push_back("mix " + std::to_string(k + 1));
  TextTable t(header);
  if (r.mixes.empty()) return t;
  auto row = [&](const std::string& name, auto value) {
    std::vector<std::string> cells = {name};
    for (const auto& m : r.mixes) cells.push_back(value(m));
    t.addRow(cells);
  };
  for (size_t i = 0; i < r.mixes.front().kg_per_m3.size(); ++i) {
    const std::string name = r.mixes.front().kg_per_m3[i].first;
    row(name + " (kg/m3)", [&](const core::DesignedMix& m) {
      for (const auto& [n, v] : m.kg_per_m3)
        if (n == name) return fixed(v, 1);
      return std::string("-");
    });
  }
  if (r.mixes.front().recipe.fibres)
    row("steel fibres (kg/m3)", [](const core::DesignedMix& m) {
      return m.recipe.fibres ? fixed(m.recipe.fibres->massKgPerM3(), 1) : std::string("-");
    });
  row("volume (m3)", [](const core::DesignedMix& m) { return fixed(m.volume_m3, 4); });
  row("SP/w", [](const core::DesignedMix& m) { return fixed(m.superplasticiser_to_water, 3); });
  row("w/b", [](const core::DesignedMix& m) { return fixed(m.water_to_binder, 3); });
  row("w/c", [](const core::DesignedMix& m) { return fixed(m.water_to_cement, 3); });
  row("paste/solids", [](const core::DesignedMix& m) { return fixed(m.paste_to_solids, 3); });
  row("eta without fibres (Pa s)",
      [](const core::DesignedMix& m) { return fixed(m.plastic_viscosity_without_fibres_pa_s, 2); });
  row("eta with fibres (Pa s)",
      [](const core::DesignedMix& m) { return fixed(m.plastic_viscosity_pa_s, 2); });
  row("error (%)", [](const core::DesignedMix& m) {
    return fixed(std::abs(m.error_pct) < 0.005 ? 0.0 : m.error_pct, 2);  // no "-0.00"
  });
  auto time = [](const std::optional<double>& v, bool extrapolated) {
    return v ? fixed(*v, 2) + (extrapolated ? "*" : "") : std::string("-");
  };
  row("t500 (s)", [&](const core::DesignedMix& m) {
    return time(m.predicted.t500_s, m.predicted.extrapolated);
  });
  row("L-box t200 (s)", [&](const core::DesignedMix& m) {
    return time(m.predicted.t200_s, m.predicted.extrapolated);
  });
  row("L-box t400 (s)", [&](const core::DesignedMix& m) {
    return time(m.predicted.t400_s, m.predicted.extrapolated);
  });
  row("L-box level-off (s)", [&](const core::DesignedMix& m) {
    return time(m.predicted.level_off_s, m.predicted.extrapolated);
  });
  row("EN 206 classes", [](const core::DesignedMix& m) {
    std::string s;
    for (const auto& [f, c] : m.classes.asMap()) s += (s.empty() ? "" : " ") + c;
    return s.empty() ? std::string("-") : s;
  });
  row("cost (EUR/m3)", [](const core::DesignedMix& m) { return fixed(m.cost_eur_m3, 1); });
  row("CO2 (kg/m3)", [](const core::DesignedMix& m) { return fixed(m.co2_kg_m3, 1); });
  return t;
}

std::string infeasibleMessage(const core::DesignResult& r, const core::DesignRequest& rq) {
  std::string msg = "design infeasible for grade " + rq.grade.id;
  if (r.binding.empty()) return msg + ": " + r.info;
  msg += ": binding constraint " + r.binding.front().name + ": " + r.binding.front().message;
  for (size_t i = 1; i < r.binding.size(); ++i)
    msg += "; held back by " + r.binding[i].name + " (" + r.binding[i].message + ")";
  return msg;
}

std::int64_t storeDesign(Database& db, const core::DesignRequest& rq, const ordered_json& inputs,
                         ordered_json& result_json) {
  DesignRecord d;
  d.grade = rq.grade.id;
  d.objective = core::toString(rq.objective);
  d.inputs_json = inputs.dump();
  d.results_json = result_json.dump();
  std::vector<RecipeRecord> mixes;
  for (const auto& m : result_json["mixes"]) {
    RecipeRecord rec;
    rec.name = m.value("name", std::string("designed mix"));
    rec.json = m.dump();
    mixes.push_back(rec);
  }
  return db.addDesign(d, mixes);
}

void setupDesignCommand(CLI::App& parent, AppContext& ctx) {
  auto o = std::make_shared<DesignCommandOptions>();
  auto* cmd = parent.add_subcommand(
      "design",
      "Design N distinct mixes of a strength grade (exactly 1 m3) at a target plastic viscosity");
  cmd->add_option("--grade", o->grade,
                  "Strength grade: 35, 45, 60, 80, 100, 100f, 140, 160 or C50/60-style")
      ->required();
  cmd->add_option("--target-viscosity", o->target_viscosity_pa_s,
                  "Target plastic viscosity without fibres, Pa s (default: the grade's)")
      ->check(checks::positive("Pa s"));
  cmd->add_option("--count", o->count, "Number of distinct mixes")
      ->capture_default_str()
      ->check(checks::integerRange(1, 50));
  cmd->add_option("--fibres", o->fibres_volume_fraction,
                  "Steel fibres, volume fraction (default: the grade's)")
      ->check(checks::range(0.0, 0.1));
  cmd->add_option("--objective", o->objective, "What to optimise with the remaining freedom")
      ->capture_default_str()
      ->check(CLI::IsMember({"closest", "min-cement", "min-cost", "min-co2"}));
  cmd->add_option("--air", o->air_pct, "Entrapped air, % of the volume")
      ->capture_default_str()
      ->check(checks::range(0.0, 10.0, "%"));
  cmd->add_option("--tolerance", o->tolerance_pct, "Tolerance on the viscosity, % of the target")
      ->capture_default_str()
      ->check(checks::range(0.1, 50.0, "%"));
  cmd->add_flag("--json", o->json, "JSON output");
  cmd->add_option("--out", o->out,
                  "Also write each mix as DIR/<grade>_mix<K>.json and DIR/design.json");
  cmd->callback([o, &ctx] { runDesign(*o, ctx); });
}

void runDesign(const DesignCommandOptions& o, const AppContext& ctx) {
  if (!o.out.empty()) checkOutputDirectory(o.out, "--out");
  auto db = openProjectDatabase(ctx);
  const core::DesignRequest rq = makeDesignRequest(o, ctx, *db);
  const ordered_json inputs = designInputsJson(o, rq);
  const core::DesignResult r = core::designMixes(rq);
  ordered_json j = designResultJson(r, rq, inputs);
  if (!r.feasible || r.mixes.empty()) {
    if (o.json) std::cout << j.dump(2) << "\n";
    throw core::CommandFailed(infeasibleMessage(r, rq), core::ExitCode::Infeasible);
  }
  // The design and its files are stored all or nothing: the files are staged and renamed
  // into place inside the database transaction, which commits last.
  Database::Transaction tx(*db);
  const std::int64_t id = storeDesign(*db, rq, inputs, j);
  ordered_json out;
  out["design_id"] = "design:" + std::to_string(id);
  for (auto& [k, v] : j.items()) out[k] = v;
  if (!o.out.empty()) {
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec) throw core::FileError("--out " + o.out + ": cannot create it: " + ec.message());
    AtomicFileSet files;
    int k = 1;
    for (const auto& m : out["mixes"])
      files.stage(
          (fs::path(o.out) / (rq.grade.id + "_mix" + std::to_string(k++) + ".json")).string(),
          m.dump(2) + "\n");
    files.stage((fs::path(o.out) / "design.json").string(), out.dump(2) + "\n");
    files.commit();
  }
  tx.commit();
  if (static_cast<int>(r.mixes.size()) < r.requested)
    printWarning(ctx, "found " + std::to_string(r.mixes.size()) + " distinct mixes of the " +
                          std::to_string(r.requested) + " asked for: " + r.info);

  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << "Grade " << rq.grade.id << " (" << rq.grade.cube_strength_mpa
            << " MPa): " << r.mixes.size() << " mixes, objective " << core::toString(rq.objective)
            << ", target "
            << fixed(rq.target_viscosity_pa_s.value_or(rq.grade.target_viscosity_pa_s), 2)
            << " Pa s without fibres; stored as design:" << id << "\n\n";
  std::cout << designTable(r).str();
  if (!r.mixes.empty())
    std::cout << "\npredictions from table " << r.mixes.front().predicted.table
              << " (* extrapolated beyond the table)\n";
}

}  // namespace sccmix::app

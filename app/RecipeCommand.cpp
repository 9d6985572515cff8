#include "RecipeCommand.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "AppContext.h"
#include "Database.h"
#include "DesignCommand.h"
#include "FlowSource.h"
#include "MixOutput.h"
#include "RecipeFile.h"
#include "StrengthModelFile.h"
#include "TextTable.h"
#include "Warnings.h"
#include "core/Viscosity.h"

namespace sccmix::app {

void setupRecipeCommand(CLI::App& parent, AppContext& ctx) {
  auto* recipe = parent.add_subcommand("recipe", "Inspect recipes (kg per m3 of concrete)");
  recipe->require_subcommand(1);
  auto opt = std::make_shared<RecipeShowOptions>();
  auto* show =
      recipe->add_subcommand("show", "Volumes, binder, ratios, paste/solids and fresh density");
  show->add_option("RECIPE", opt->recipe, "Reference mix id (mix1 ... mix8) or recipe file")
      ->required();
  show->add_flag("--json", opt->json, "JSON output");
  addFlowSourceOptions(*show, opt->flow);
  show->callback([opt, &ctx] { runRecipeShow(*opt, ctx); });
}

nlohmann::ordered_json recipeShowJson(const LoadedRecipe& loaded, const core::RecipeSummary& s,
                                      const std::optional<core::StrengthPrediction>& strength) {
  nlohmann::ordered_json j;
  j["recipe"] = loaded.recipe.id;
  j["source"] = loaded.source;
  nlohmann::ordered_json vols = nlohmann::ordered_json::array();
  for (const auto& v : s.volumes)
    vols.push_back(
        {{"constituent", v.name}, {"kg_per_m3", v.mass_kg_m3}, {"volume_m3", v.volume_m3}});
  j["constituents"] = vols;
  j["total_volume_m3"] = s.total_volume_m3;
  j["total_mass_kg_per_m3"] = s.total_mass_kg;
  j["binder_kg_m3"] = s.binder_kg_m3;
  j["cement_kg_m3"] = s.cement_kg_m3;
  j["water_kg_m3"] = s.water_kg_m3;
  j["superplasticiser_kg_m3"] = s.superplasticiser_kg_m3;
  j["water_to_binder"] = s.water_to_binder;
  j["water_to_cement"] = s.water_to_cement;
  j["superplasticiser_to_water"] = s.superplasticiser_to_water;
  j["paste_volume_m3"] = s.paste_volume_m3;
  j["solids_volume_m3"] = s.solids_volume_m3;
  j["paste_to_solids"] = s.paste_to_solids;
  j["fresh_density_kg_m3"] = s.fresh_density_kg_m3;
  j["warnings"] = s.warnings;
  if (strength) j["strength"] = strengthPredictionJson(*strength);
  return j;
}

std::optional<core::FlowTimePrediction> recipeFlowTimes(const FlowSourceOptions& flowOptions,
                                                        const core::Recipe& recipe,
                                                        const core::RecipeSummary& s,
                                                        const AppContext& ctx) {
  double eta = 0;
  try {
    core::ViscosityOptions vo;
    vo.paste_model = ctx.pasteModel();
    eta = core::estimateViscosity(recipe, vo).plastic_viscosity_pa_s;
  } catch (const core::InputError& e) {
    printWarning(ctx, std::string("no predicted flow times: ") + e.what());
    return std::nullopt;
  }
  const std::unique_ptr<Database> db = std::filesystem::exists(ctx.dbPath())
                                           ? openProjectDatabase(ctx, DbUse::Read)
                                           : std::make_unique<Database>(":memory:");
  const FlowSource& flow = loadFlowSource(flowOptions, ctx, *db);
  return flow.predict(eta, s.fresh_density_kg_m3);
}

void runRecipeShow(const RecipeShowOptions& o, const AppContext& ctx) {
  const LoadedRecipe loaded = loadRecipeFile(o.recipe, ctx);
  const core::RecipeSummary s = core::computeRecipeSummary(loaded.recipe);
  printWarnings(ctx, loaded.warnings);
  std::optional<core::StrengthPrediction> strength;
  if (const core::StrengthModels* models = findStrengthModels(ctx))
    strength = core::predictStrength(*models, loaded.recipe);
  const std::optional<core::FlowTimePrediction> flow =
      recipeFlowTimes(o.flow, loaded.recipe, s, ctx);

  if (o.json) {
    nlohmann::ordered_json j = recipeShowJson(loaded, s, strength);
    if (flow) j["predicted"] = predictionJson(*flow);
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << loaded.recipe.name << "  (" << loaded.source << ")\n\n";
  TextTable t({"constituent", "kg/m3", "volume m3"});
  for (const auto& v : s.volumes) t.addRow({v.name, fixed(v.mass_kg_m3, 2), fixed(v.volume_m3, 4)});
  t.addRow({"total", fixed(s.total_mass_kg, 2), fixed(s.total_volume_m3, 4)});
  std::cout << t.str() << "\n";
  TextTable r({"figure", "value"});
  r.addRow({"binder (kg/m3)", fixed(s.binder_kg_m3, 1)});
  r.addRow({"water/binder", fixed(s.water_to_binder, 3)});
  r.addRow({"water/cement", fixed(s.water_to_cement, 3)});
  r.addRow({"SP/water", fixed(s.superplasticiser_to_water, 3)});
  r.addRow({"paste volume (m3)", fixed(s.paste_volume_m3, 4)});
  r.addRow({"solids volume (m3)", fixed(s.solids_volume_m3, 4)});
  r.addRow({"paste/solids", fixed(s.paste_to_solids, 3)});
  r.addRow({"fresh density (kg/m3)", fixed(s.fresh_density_kg_m3, 1)});
  if (strength) {  // one figure per cell, so that the table keeps its widths
    r.addRow({"cube strength (MPa)", fixed(strength->cube_strength_mpa, 1)});
    r.addRow({"cube sigma (MPa)", fixed(strength->cube_strength_uncertainty_mpa, 1)});
    r.addRow({"cyl. strength (MPa)", fixed(strength->cylinder_strength_mpa, 1)});
    r.addRow({"cyl. sigma (MPa)", fixed(strength->cylinder_strength_uncertainty_mpa, 1)});
    r.addRow({"strength class", strength->strength_class.value_or("< C8/10")});
  }
  if (flow) {
    auto time = [&](const std::optional<double>& v, const std::optional<double>& sd, int k) {
      return v ? timeWithSd(v, sd, 2) + (flow->outputExtrapolated(k) ? "*" : "") : std::string("-");
    };
    r.addRow({"eta (Pa s)", fixed(flow->plastic_viscosity_pa_s, 2)});
    r.addRow({"t500 (s)", time(flow->t500_s, flow->t500_sd_s, 0)});
    r.addRow({"L-box t200 (s)", time(flow->t200_s, flow->t200_sd_s, 1)});
    r.addRow({"L-box t400 (s)", time(flow->t400_s, flow->t400_sd_s, 2)});
    r.addRow({"L-box level-off (s)", time(flow->level_off_s, flow->level_off_sd_s, 3)});
  }
  std::cout << r.str();
  if (strength)
    std::cout << "strength: predicted mean 28-day and 1 sigma by " << strength->model
              << ", class EN 206 (sccmix strength " << o.recipe << ")\n";
  if (flow) std::cout << predictionSourceText(*flow) << "\n";
}

}  // namespace sccmix::app

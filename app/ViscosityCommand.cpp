#include "ViscosityCommand.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "AppContext.h"
#include "OptionChecks.h"
#include "RecipeFile.h"
#include "TextTable.h"
#include "Warnings.h"
#include "core/Viscosity.h"

namespace sccmix::app {

void setupViscosityCommand(CLI::App& parent, AppContext& ctx) {
  auto opt = std::make_shared<ViscosityCommandOptions>();
  auto* cmd = parent.add_subcommand(
      "viscosity", "Plastic viscosity of a recipe, step by step (Ghanbari & Karihaloo 2009)");
  cmd->add_option("RECIPE", opt->recipe, "Reference mix id (mix1 ... mix8) or recipe file")
      ->required();
  cmd->add_option("--paste-viscosity", opt->paste_viscosity_pa_s,
                  "Paste viscosity in Pa s (overrides the recipe's; default: the recipe's, else "
                  "the paste model)")
      ->check(checks::positive("Pa s", core::PhysicalLimits::max_paste_viscosity_pa_s));
  cmd->add_option("--order", opt->order,
                  "Solid phases in the order they are added, finest first (comma list)")
      ->delimiter(',');
  cmd->add_option("--phi-max", opt->phi_max, "Maximum packing fraction phi_m [4.4]")
      ->capture_default_str()
      ->check(checks::range(0.3, 0.95));
  cmd->add_option("--intrinsic-viscosity", opt->intrinsic_viscosity,
                  "Intrinsic viscosity [eta] [4.3-4.4]")
      ->capture_default_str()
      ->check(checks::range(1.0, 10.0));
  cmd->add_flag("--json", opt->json, "JSON output");
  cmd->callback([opt, &ctx] { runViscosity(*opt, ctx); });
}

core::ViscosityResult recipeViscosity(const core::Recipe& recipe, const ViscosityCommandOptions& o,
                                      const AppContext& ctx) {
  core::ViscosityOptions vo;
  vo.suspension.max_packing = o.phi_max;
  vo.suspension.intrinsic_viscosity = o.intrinsic_viscosity;
  vo.order = o.order;
  vo.paste_viscosity_pa_s = o.paste_viscosity_pa_s;
  vo.paste_model = ctx.pasteModel();
  return core::estimateViscosity(recipe, vo);
}

nlohmann::ordered_json viscosityJson(const core::Recipe& recipe, const core::ViscosityResult& r,
                                     const ViscosityCommandOptions& o) {
  nlohmann::ordered_json j;
  j["recipe"] = recipe.id;
  j["paste_viscosity_pa_s"] = r.paste_viscosity_pa_s;
  j["paste_viscosity_source"] = r.paste_viscosity_source;
  j["paste_volume_m3"] = r.paste_volume_m3;
  j["phi_max"] = o.phi_max;
  j["intrinsic_viscosity"] = o.intrinsic_viscosity;
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  for (const auto& s : r.steps)
    steps.push_back({{"phase", s.phase},
                     {"volume_m3", s.volume_m3},
                     {"phi", s.phi},
                     {"factor", s.factor},
                     {"model", s.model},
                     {"viscosity_pa_s", s.viscosity_pa_s}});
  j["steps"] = steps;
  j["plastic_viscosity_without_fibres_pa_s"] = r.plastic_viscosity_without_fibres_pa_s;
  j["plastic_viscosity_pa_s"] = r.plastic_viscosity_pa_s;
  return j;
}

void runViscosity(const ViscosityCommandOptions& o, const AppContext& ctx) {
  const LoadedRecipe loaded = loadRecipeFile(o.recipe, ctx);
  printWarnings(ctx, loaded.warnings);
  const core::ViscosityResult r = recipeViscosity(loaded.recipe, o, ctx);
  const bool modelled = r.paste_viscosity_source.rfind("model:", 0) == 0;

  if (o.json) {
    std::cout << viscosityJson(loaded.recipe, r, o).dump(2) << "\n";
    return;
  }
  std::cout << "Plastic viscosity of " << loaded.recipe.name << "\n";
  std::cout << "paste (cement + water + admixtures): " << fixed(r.paste_volume_m3, 4) << " m3, "
            << fixed(r.paste_viscosity_pa_s, 3) << " Pa s"
            << (modelled ? "  [estimated by the paste model " + r.paste_viscosity_source.substr(6) +
                               ": the recipe gives no measured paste viscosity]"
                : r.paste_viscosity_source == "option" ? "  [--paste-viscosity]"
                                                       : "  [recipe]")
            << "\n\n";
  TextTable t({"step", "phase", "phi", "factor", "model", "viscosity Pa s"});
  int i = 1;
  for (const auto& s : r.steps)
    t.addRow({std::to_string(i++), s.phase, fixed(s.phi, 4), fixed(s.factor, 4), s.model,
              fixed(s.viscosity_pa_s, 3)});
  std::cout << t.str() << "\n";
  std::cout << "plastic viscosity without fibres: "
            << fixed(r.plastic_viscosity_without_fibres_pa_s, 2) << " Pa s\n";
  std::cout << "plastic viscosity:                " << fixed(r.plastic_viscosity_pa_s, 2)
            << " Pa s\n";
}

}  // namespace sccmix::app

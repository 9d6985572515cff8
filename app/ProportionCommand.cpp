#include "ProportionCommand.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "AppContext.h"
#include "DataFiles.h"
#include "Database.h"
#include "FlowSource.h"
#include "MixOutput.h"
#include "OptionChecks.h"
#include "TextTable.h"
#include "Warnings.h"
#include "core/Errors.h"

namespace sccmix::app {

using nlohmann::ordered_json;

namespace {

double parseValue(const std::string& text, const std::string& entry) {
  auto parseNumber = [&](const std::string& s) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size() || !std::isfinite(v))
      throw core::UsageError("--t " + entry + ": \"" + s + "\" is not a number");
    return v;
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos) return parseNumber(text);
  const double den = parseNumber(text.substr(slash + 1));
  if (den == 0) throw core::UsageError("--t " + entry + ": division by zero");
  return parseNumber(text.substr(0, slash)) / den;
}

const std::vector<core::PhaseShare>& workedExampleT() {
  static const std::vector<core::PhaseShare> t = {{"micro_silica", 1.5},
                                                  {"limestone_powder", 1 / 1.5},
                                                  {"sand", 0.87},
                                                  {"coarse_aggregate", 1 / 0.87}};
  return t;
}

}  // namespace

std::vector<core::PhaseShare> parseTList(const std::vector<std::string>& t,
                                         const std::vector<std::string>& order) {
  std::vector<core::PhaseShare> out;
  size_t plain = 0;
  for (const auto& entry : t) {
    const auto eq = entry.find('=');
    if (eq != std::string::npos) {
      const std::string phase = entry.substr(0, eq);
      if (phase.empty())
        throw core::UsageError("--t " + entry + ": phase name missing (phase=value)");
      for (const auto& s : out)
        if (s.phase == phase) throw core::UsageError("--t: phase " + phase + " given twice");
      out.push_back({phase, parseValue(entry.substr(eq + 1), entry)});
    } else {
      if (plain >= order.size())
        throw core::UsageError(
            "--t " + entry +
            ": a plain value needs a phase: give --order with one phase per value, "
            "or write phase=value");
      out.push_back({order[plain++], parseValue(entry, entry)});
    }
  }
  return out;
}

core::ProportioningInput proportioningInput(const ProportionCommandOptions& o,
                                            const AppContext& ctx) {
  core::ProportioningInput in;
  in.target_viscosity_pa_s = o.target_viscosity_pa_s;
  in.paste_viscosity_pa_s = o.paste_viscosity_pa_s;
  in.cement_kg_m3 = o.cement_kg_m3;
  in.water_kg_m3 = o.water_kg_m3;
  in.superplasticiser_kg_m3 = o.superplasticiser_kg_m3;
  if (o.t.empty() && o.order.empty()) {
    in.t = workedExampleT();
    in.order = {"micro_silica", "limestone_powder", "coarse_aggregate", "sand"};
  } else if (o.t.empty()) {
    for (const auto& p : o.order) in.t.push_back({p, 1.0});  // equal shares
    in.order = o.order;
  } else {
    in.t = parseTList(o.t, o.order);
    in.order = o.order;
  }
  in.water_to_binder = o.water_to_binder;
  in.superplasticiser_to_water = o.superplasticiser_to_water;
  in.fibres_volume_fraction = o.fibres_volume_fraction;
  in.fibre_length_m = o.fibre_length_mm * 1e-3;
  in.fibre_diameter_m = o.fibre_diameter_mm * 1e-3;
  if (const core::Material* steel = ctx.materials().find("steel_fibre"))
    in.fibre_density_kg_m3 = steel->density_kg_m3;
  in.tolerance = o.tolerance_pct / 100.0;
  in.paste_model = ctx.pasteModel();
  return in;
}

void setupProportionCommand(CLI::App& parent, AppContext& ctx) {
  auto o = std::make_shared<ProportionCommandOptions>();
  auto* cmd = parent.add_subcommand(
      "proportion",
      "Proportion a mix to a target plastic viscosity by the thesis's Ch. 7 method (ten steps)");
  cmd->add_option("--target-viscosity", o->target_viscosity_pa_s,
                  "Target plastic viscosity without fibres, Pa s")
      ->capture_default_str()
      ->check(checks::positive("Pa s"));
  cmd->add_option("--paste-viscosity", o->paste_viscosity_pa_s,
                  "Paste viscosity for step 2, Pa s (default: the paste model's estimate)")
      ->check(checks::positive("Pa s", core::PhysicalLimits::max_paste_viscosity_pa_s));
  cmd->add_option("--cement", o->cement_kg_m3, "Step 1: assumed cement content, kg/m3")
      ->capture_default_str()
      ->check(checks::positive("kg/m3"));
  cmd->add_option("--water", o->water_kg_m3, "Step 1: water of the reference mix, kg/m3")
      ->capture_default_str()
      ->check(checks::positive("kg/m3"));
  cmd->add_option("--superplasticiser", o->superplasticiser_kg_m3,
                  "Step 1: SP of the reference mix, kg/m3")
      ->capture_default_str()
      ->check(checks::nonNegative("kg/m3"));
  cmd->add_option(
         "--t", o->t,
         "Step 2: t_i per phase, product 1: phase=value,... or values in the order of --order "
         "(fractions such as 1/0.87 allowed; default: the worked example's)")
      ->delimiter(',');
  cmd->add_option("--order", o->order,
                  "Steps 3-4: solid phases in the order they are added, finest first")
      ->delimiter(',');
  cmd->add_option("--water-binder", o->water_to_binder, "Step 5: water/binder by mass")
      ->capture_default_str()
      ->check(checks::range(0.05, 2.0));
  cmd->add_option("--sp-water", o->superplasticiser_to_water, "Step 6: SP/water by mass")
      ->capture_default_str()
      ->check(checks::range(0.0, 1.0));
  cmd->add_option("--fibres", o->fibres_volume_fraction,
                  "Steel fibres, volume fraction (e.g. 0.005)")
      ->capture_default_str()
      ->check(checks::range(0.0, 0.1));
  cmd->add_option("--fibre-length-mm", o->fibre_length_mm, "Fibre length, mm")
      ->capture_default_str()
      ->check(checks::positive("mm"));
  cmd->add_option("--fibre-diameter-mm", o->fibre_diameter_mm, "Fibre diameter, mm")
      ->capture_default_str()
      ->check(checks::positive("mm"));
  cmd->add_option("--tolerance", o->tolerance_pct,
                  "Step 9: tolerance on the viscosity, % of the target")
      ->capture_default_str()
      ->check(checks::range(0.01, 50.0, "%"));
  cmd->add_flag("--json", o->json, "JSON output");
  addFlowSourceOptions(*cmd, o->flow);
  cmd->callback([o, &ctx] { runProportion(*o, ctx); });
}

namespace {

/// The inputs as the recipe's provenance records them.
ordered_json proportionInputsJson(const ProportionCommandOptions& o,
                                  const core::ProportioningInput& in) {
  ordered_json inputs;
  inputs["target_viscosity_pa_s"] = o.target_viscosity_pa_s;
  inputs["paste_viscosity_pa_s"] =
      o.paste_viscosity_pa_s ? ordered_json(*o.paste_viscosity_pa_s) : ordered_json();
  inputs["cement_kg_m3"] = o.cement_kg_m3;
  inputs["water_kg_m3"] = o.water_kg_m3;
  inputs["superplasticiser_kg_m3"] = o.superplasticiser_kg_m3;
  ordered_json tj = ordered_json::object();
  for (const auto& s : in.t) tj[s.phase] = s.t;
  inputs["t"] = tj;
  inputs["order"] = in.order;
  inputs["water_to_binder"] = o.water_to_binder;
  inputs["superplasticiser_to_water"] = o.superplasticiser_to_water;
  inputs["fibres_volume_fraction"] = o.fibres_volume_fraction;
  inputs["fibre_length_mm"] = o.fibre_length_mm;
  inputs["fibre_diameter_mm"] = o.fibre_diameter_mm;
  inputs["tolerance_pct"] = o.tolerance_pct;

  return inputs;
}

/// `proportion --json`: u, x, phi, every trial, the scaled recipe and its predictions.
void printProportionJson(const ProportionCommandOptions& o, const core::ProportioningResult& r,
                         const core::FreshClasses& classes, const core::Recipe& final_recipe,
                         const ordered_json& target, const ordered_json& inputs) {
  const core::FlowTimePrediction& pred = r.predicted;
  ordered_json j;
  j["method"] = "deeb-karihaloo-2013";
  j["target_viscosity_pa_s"] = o.target_viscosity_pa_s;
  j["u"] = r.u;
  j["x"] = r.x;
  ordered_json phi = ordered_json::object();
  for (const auto& p : r.phi) phi[p.phase] = p.phi;
  j["phi"] = phi;
  ordered_json trials = ordered_json::array();
  for (const auto& t : r.trials) {
    ordered_json kg = ordered_json::object();
    for (const auto& [n, m] : t.kg_per_m3) kg[n] = m;
    ordered_json tr;
    tr["trial"] = t.trial;
    tr["cement_kg_m3"] = t.cement_kg_m3;
    tr["kg_per_m3"] = kg;
    tr["volume_m3"] = t.volume_m3;
    tr["paste_viscosity_pa_s"] = t.paste_viscosity_pa_s;
    tr["paste_viscosity_source"] = t.paste_viscosity_source;
    tr["plastic_viscosity_without_fibres_pa_s"] = t.plastic_viscosity_without_fibres_pa_s;
    tr["fibre_factor"] = t.fibre_factor;
    tr["plastic_viscosity_pa_s"] = t.plastic_viscosity_pa_s;
    tr["error_pct"] = t.error_pct;
    tr["within_tolerance"] = t.within_tolerance;
    trials.push_back(tr);
  }
  j["trials"] = trials;
  j["converged"] = r.converged;
  j["iterations"] = r.iterations;
  j["info"] = r.info;
  // the last trial scaled to 1 m3 (the method does not hold the volume), and its viscosity
  j["unscaled_volume_m3"] = r.unscaled_volume_m3;
  j["scale_factor"] = 1.0 / r.unscaled_volume_m3;
  j["recipe_plastic_viscosity_without_fibres_pa_s"] = r.recipe_viscosity_without_fibres_pa_s;
  j["recipe_plastic_viscosity_pa_s"] = r.recipe_viscosity_pa_s;
  j["predicted"] = predictionJson(pred);
  j["classes"] = classesJson(classes);
  j["recipe"] = recipeJsonWithProvenance(final_recipe, "deeb-karihaloo-2013", target, inputs);
  std::cout << j.dump(2) << "\n";
}

/// The text output: the phases, a row per trial, the scaled recipe, predictions and classes.
void printProportionText(const ProportionCommandOptions& o, const core::ProportioningResult& r,
                         const core::FreshClasses& classes) {
  const core::FlowTimePrediction& pred = r.predicted;
  std::cout << "Proportioning to " << fixed(o.target_viscosity_pa_s, 2)
            << " Pa s without fibres (thesis Ch. 7, Deeb & Karihaloo 2013)\n";
  std::cout << "u = " << fixed(r.u, 5) << ", x = " << fixed(r.x, 5) << "\n\n";
  TextTable pt({"phase", "t", "phi"});
  for (const auto& p : r.phi) pt.addRow({p.phase, fixed(p.t, 4), fixed(p.phi, 4)});
  std::cout << pt.str() << "\n";
  std::vector<std::string> header = {"trial"};
  if (!r.trials.empty())
    for (const auto& [n, m] : r.trials.front().kg_per_m3) header.push_back(n + " kg");
  for (const char* h : {"V m3", "eta_p Pa s", "eta_NF Pa s", "eta Pa s", "error %"})
    header.push_back(h);
  TextTable tt(header);
  for (const auto& t : r.trials) {
    std::vector<std::string> row = {std::to_string(t.trial)};
    for (const auto& [n, m] : t.kg_per_m3) row.push_back(fixed(m, 2));
    row.push_back(fixed(t.volume_m3, 4));
    row.push_back(fixed(t.paste_viscosity_pa_s, 3));
    row.push_back(fixed(t.plastic_viscosity_without_fibres_pa_s, 2));
    row.push_back(fixed(t.plastic_viscosity_pa_s, 2));
    row.push_back(fixed(t.error_pct, 2));
    tt.addRow(row);
  }
  std::cout << tt.str() << "\n";
  std::cout << (r.converged ? "" : "NOT converged: ") << r.info << "\n";
  std::cout << "recipe: trial " << r.iterations << " scaled from " << fixed(r.unscaled_volume_m3, 4)
            << " m3 to 1 m3 (x " << fixed(1.0 / r.unscaled_volume_m3, 4) << "): eta_NF "
            << fixed(r.recipe_viscosity_without_fibres_pa_s, 2) << " Pa s, eta "
            << fixed(r.recipe_viscosity_pa_s, 2) << " Pa s\n";
  auto show = [](const std::optional<double>& v, const std::optional<double>& sd) {
    return v ? timeWithSd(v, sd, 2) + " s" : std::string("-");
  };
  std::cout << "predicted (" << (pred.model == "monotone" ? "table " : pred.model + " on ")
            << pred.table << (pred.extrapolated ? ", extrapolated" : "") << "): t500 "
            << show(pred.t500_s, pred.t500_sd_s) << ", L-box t200 "
            << show(pred.t200_s, pred.t200_sd_s) << ", t400 " << show(pred.t400_s, pred.t400_sd_s)
            << ", level-off " << show(pred.level_off_s, pred.level_off_sd_s) << "\n";
  std::string cls;
  for (const auto& [f, c] : classes.asMap()) cls += (cls.empty() ? "" : ", ") + c;
  std::cout << "EN 206 classes: " << (cls.empty() ? "-" : cls) << "\n";
}

}  // namespace

void runProportion(const ProportionCommandOptions& o, const AppContext& ctx) {
  core::ProportioningInput in = proportioningInput(o, ctx);
  // Step 10: flow times from the database's correlation table.
  auto db = openProjectDatabase(ctx);
  const FlowSource& flow = loadFlowSource(o.flow, ctx, *db);
  in.correlation = flow.tables.front();
  in.surrogate = flow.surrogate;
  in.yield_stress_pa = flow.yield_stress_pa;
  const core::ProportioningResult r = core::proportionToViscosity(in, ctx.materials());
  const double final_eta = r.recipe_viscosity_pa_s;
  const core::FlowTimePrediction& pred = r.predicted;
  const core::FreshClasses classes = classesFromPrediction(loadClassRules(ctx), pred);

  const ordered_json inputs = proportionInputsJson(o, in);

  core::Recipe final_recipe = r.recipe;
  if (final_recipe.id.empty()) final_recipe.id = "proportioned";
  if (final_recipe.name.empty())
    final_recipe.name = "Proportioned to " + fixed(o.target_viscosity_pa_s, 2) + " Pa s";
  const ordered_json target = {{"plastic_viscosity_without_fibres_pa_s", o.target_viscosity_pa_s},
                               {"tolerance_pct", o.tolerance_pct}};

  if (o.json)
    printProportionJson(o, r, classes, final_recipe, target, inputs);
  else
    printProportionText(o, r, classes);
  if (pred.extrapolated && pred.model == "monotone")
    printWarning(ctx, "the viscosity " + fixed(final_eta, 2) + " Pa s lies outside table " +
                          pred.table + " (" + fixed(pred.table_min_viscosity_pa_s, 1) + "-" +
                          fixed(pred.table_max_viscosity_pa_s, 1) +
                          " Pa s): flow times extrapolated");
  else if (pred.extrapolated) {
    std::string which;
    for (const auto& e : pred.extrapolated_inputs) which += (which.empty() ? "" : ", ") + e;
    printWarning(ctx, "the mix lies outside the rows of " + pred.table + " in " + which +
                          ": flow times extrapolated");
  }
  if (!r.converged)
    throw core::CommandFailed("proportioning did not reach " + fixed(o.target_viscosity_pa_s, 2) +
                                  " Pa s within " + fixed(o.tolerance_pct, 2) + " %: " + r.info,
                              core::ExitCode::Infeasible);
}

}  // namespace sccmix::app

#include "StrengthCommand.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

#include "ExportCommand.h"
#include "JsonFile.h"
#include "StrengthModelFile.h"
#include "TextTable.h"
#include "Warnings.h"
#include "core/Errors.h"
#include "core/StrengthFit_NLopt.h"

#ifndef SCCMIX_VERSION
#define SCCMIX_VERSION "0.0.0"
#endif

namespace sccmix::app {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

constexpr const char* kAbout =
    "Strength models of sccmix (core/Strength.h, docs/strength.md): the mean 28-day cube "
    "strength from composition by Feret's law (Feret 1892) and by Bolomey's (Bolomey 1935), "
    "each with efficiency factors k for the supplementary binders (de Larrard 1999; EN 206's "
    "k-value concept). The constants are a least-squares calibration on the thesis's eight "
    "reference mixes (Tables 4.1-4.3: cube strengths 35-160 MPa), written by `sccmix strength "
    "fit --out data/strength_model.json`; 'fit': false holds a constant at its value. The "
    "margin is the difference between the mean and the characteristic strength.";
constexpr const char* kMarginReason =
    "f_cm = f_ck + 8 MPa, the relation of mean and characteristic strength of EN 1992-1-1 "
    "Table 3.1 (about 1.645 sigma for a production standard deviation of 5 MPa, the margin "
    "EN 206's conformity criteria leave a producer); designs aim at f_ck + margin";

/// The parameters to fit from: the current file's, else the model's defaults.
std::vector<core::StrengthParameter> startParameters(const core::StrengthModel& model,
                                                     const core::StrengthModels* current) {
  if (current)
    for (const auto& m : current->models)
      if (m.model->id() == model.id()) return m.parameters;
  return model.defaultParameters();
}

std::string withError(double v, double se, int digits) {
  return std::isnan(se) ? fixed(v, digits) : fixed(v, digits) + " +- " + fixed(se, digits);
}

std::string strengthCell(const core::StrengthPrediction& p, bool cube) {
  return cube ? fixed(p.cube_strength_mpa, 1) + " +- " + fixed(p.cube_strength_uncertainty_mpa, 1)
              : fixed(p.cylinder_strength_mpa, 1) + " +- " +
                    fixed(p.cylinder_strength_uncertainty_mpa, 1);
}

void printFit(const ordered_json& j) {
  std::cout << "Strength models calibrated on " << j["calibration_mixes"].size()
            << " reference mixes (least squares, NLopt SLSQP from a grid of starts)\n";
  for (const auto& [id, m] : j["models"].items()) {
    std::cout << "\n"
              << m["title"].get<std::string>() << " [" << id
              << "]: " << m["equation"].get<std::string>() << "\n";
    TextTable t({"parameter", "value +- standard error", "unit", "status"});
    std::string fixedNotes;
    for (const auto& [name, p] : m["parameters"].items()) {
      const double se =
          p["standard_error"].is_null() ? std::nan("") : p["standard_error"].get<double>();
      const bool fitted = p["fit"].get<bool>();
      if (!fitted) fixedNotes += "  " + name + ": " + p["source"].get<std::string>() + "\n";
      t.addRow(
          {name, withError(p["value"].get<double>(), se, 4), p["unit"].get<std::string>(),
           fitted ? (p["at_bound"].get<bool>() ? "fitted, at its bound" : "fitted") : "fixed"});
    }
    std::cout << t.str() << fixedNotes;
    const auto& f = m["fit"];
    std::cout << "rms " << fixed(f["rms_mpa"].get<double>(), 2) << " MPa, residual sd "
              << fixed(f["residual_sd_mpa"].get<double>(), 2) << " MPa, leave-one-out rms "
              << fixed(f["loo_rms_mpa"].get<double>(), 2) << " MPa\n";
  }
  std::vector<std::string> header = {"mix", "measured (MPa)"};
  for (const auto& [id, m] : j["models"].items()) {
    header.push_back(id + " fit");
    header.push_back(id + " leave-one-out");
  }
  TextTable t(header);
  for (const auto& id : j["calibration_mixes"]) {
    const std::string mix = id.get<std::string>();
    const double y = j["measured_cube_strength_mpa"][mix].get<double>();
    std::vector<std::string> row = {mix, fixed(y, 1)};
    for (const auto& [mid, m] : j["models"].items()) {
      row.push_back(fixed(y + m["fit"]["residuals_mpa"][mix].get<double>(), 1));
      row.push_back(fixed(y + m["fit"]["loo_errors_mpa"][mix].get<double>(), 1));
    }
    t.addRow(row);
  }
  std::cout << "\nPredicted mean 28-day cube strengths (MPa)\n" << t.str();
  std::cout << "default model: " << j["default_model"].get<std::string>() << "\n";
}

}  // namespace

ordered_json strengthFitJson(const StrengthFitOptions& o, const AppContext& ctx) {
  const core::StrengthModels* current = findStrengthModels(ctx);
  std::vector<std::string> ids = o.mixes;
  if (ids.empty() && current) ids = current->calibration_mixes;
  const std::vector<core::StrengthSample> samples = loadCalibrationSamples(ids, ctx);
  ordered_json j;
  j["about"] = kAbout;
  std::string best;
  double bestLoo = std::numeric_limits<double>::infinity();
  ordered_json models;
  for (const auto& id : core::strengthModelIds()) {
    const auto model = core::makeStrengthModel(id);
    const core::StrengthFitResult fit =
        core::StrengthFit_NLopt(*model, startParameters(*model, current)).fit(samples);
    models[id] = fittedModelJson(*model, fit, samples);
    if (fit.summary.loo_rms_mpa < bestLoo) {
      bestLoo = fit.summary.loo_rms_mpa;
      best = id;
    }
  }
  std::string def = o.default_model.empty() && current ? current->default_model : o.default_model;
  if (def.empty()) def = best;
  if (!models.contains(def))
    throw core::InputError("--default-model", "\"" + def + "\"",
                           "unknown; known: feret1892, bolomey1935");
  j["default_model"] = def;
  j["margin_mpa"] = current ? current->margin_mpa : 8.0;
  j["margin_reason"] =
      current && !current->margin_reason.empty() ? current->margin_reason : kMarginReason;
  ordered_json mixIds = ordered_json::array(), measured = ordered_json::object();
  for (const auto& s : samples) {
    mixIds.push_back(s.id);
    measured[s.id] = s.cube_strength_mpa;
  }
  j["calibration_mixes"] = mixIds;
  j["measured_cube_strength_mpa"] = measured;
  j["fitted_by"] = std::string("sccmix strength fit (sccmix ") + SCCMIX_VERSION + ")";
  j["models"] = models;
  return j;
}

void runStrengthFit(const StrengthFitOptions& o, const AppContext& ctx) {
  const ordered_json j = strengthFitJson(o, ctx);
  if (!o.out.empty()) writeFileAtomically(o.out, j.dump(1) + "\n");
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  printFit(j);
  if (!o.out.empty()) std::cout << "written to " << o.out << "\n";
}

void runStrength(const StrengthCommandOptions& o, const AppContext& ctx) {
  const SourcedRecipe r = loadRecipeOrDbRef(o.recipe, ctx);
  printWarnings(ctx, r.loaded.warnings);
  const core::StrengthModels& models = loadStrengthModels(ctx);
  const core::CalibratedStrengthModel& primary = models.get(o.model);
  const core::StrengthPrediction p = core::predictStrength(models, r.loaded.recipe, o.model);
  const auto& measured = r.loaded.recipe.cube_strength_mpa;
  if (o.json) {
    ordered_json j;
    j["recipe"] = r.loaded.recipe.id;
    j["source"] = r.source;
    const ordered_json pj = strengthPredictionJson(p);
    for (const auto& [k, v] : pj.items()) j[k] = v;
    j["loo_rms_mpa"] = primary.fit.loo_rms_mpa;
    j["calibration_range_mpa"] = {primary.fit.min_cube_strength_mpa,
                                  primary.fit.max_cube_strength_mpa};
    j["measured_cube_strength_mpa"] = measured ? ordered_json(*measured) : ordered_json();
    ordered_json all;
    for (const auto& m : models.models)
      all[m.model->id()] =
          strengthPredictionJson(core::predictStrength(models, r.loaded.recipe, m.model->id()));
    j["models"] = all;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << r.loaded.recipe.name << "  (" << r.source << ")\n\n";
  TextTable t({"model", "cube (MPa)", "cylinder (MPa)", "f_ck cube / cyl (MPa)", "EN 206 class",
               "leave-one-out (MPa)"});
  for (const auto& m : models.models) {
    const core::StrengthPrediction q =
        core::predictStrength(models, r.loaded.recipe, m.model->id());
    t.addRow({m.model->id() + (m.model->id() == p.model ? " *" : ""), strengthCell(q, true),
              strengthCell(q, false),
              fixed(q.characteristic_cube_strength_mpa, 1) + " / " +
                  fixed(q.characteristic_cylinder_strength_mpa, 1),
              q.strength_class ? *q.strength_class : std::string("below C8/10"),
              fixed(m.fit.loo_rms_mpa, 1)});
  }
  std::cout << t.str();
  std::cout << "mean 28-day strengths +- 1 sigma; f_ck = mean - " << fixed(models.margin_mpa, 1)
            << " MPa; * the default model, calibrated on " << primary.fit.mixes
            << " reference mixes of " << fixed(primary.fit.min_cube_strength_mpa, 0) << "-"
            << fixed(primary.fit.max_cube_strength_mpa, 0) << " MPa"
            << (p.extrapolated ? " (this mix lies outside that range: extrapolated)" : "") << "\n";
  if (measured) std::cout << "measured cube strength: " << fixed(*measured, 1) << " MPa\n";
  for (const auto& n : p.notes) std::cout << "note: " << n << "\n";
}

void setupStrengthCommand(CLI::App& parent, AppContext& ctx) {
  auto o = std::make_shared<StrengthCommandOptions>();
  auto* cmd = parent.add_subcommand(
      "strength",
      "Predicted 28-day cube and cylinder strength and EN 206 class of a recipe; "
      "`strength fit` calibrates the models");
  cmd->add_option("RECIPE", o->recipe,
                  "Reference mix id (mix1 ... mix8), recipe file, or recipe:N / design:N:K");
  cmd->add_option("--model", o->model, "Strength model (default: the file's default_model)")
      ->check(CLI::IsMember(core::strengthModelIds()));
  cmd->add_flag("--json", o->json, "JSON output");
  auto f = std::make_shared<StrengthFitOptions>();
  auto* fit =
      cmd->add_subcommand("fit", "Fit the strength models to the reference mixes' cube strengths");
  fit->add_option("--mixes", f->mixes,
                  "Calibration mixes (default: the file's list, else every "
                  "reference mix with a measured cube strength)")
      ->delimiter(',');
  fit->add_option("--default-model", f->default_model, "The model predictions use")
      ->check(CLI::IsMember(core::strengthModelIds()));
  fit->add_option("--out", f->out,
                  "Write the fitted strength model file (e.g. data/strength_model.json)");
  fit->add_flag("--json", f->json, "JSON output (the file's content)");
  fit->callback([f, &ctx] { runStrengthFit(*f, ctx); });
  cmd->callback([o, cmd, &ctx] {
    if (!cmd->get_subcommands().empty()) return;  // `strength fit` ran
    if (o->recipe.empty()) throw core::UsageError("strength: give a RECIPE, or `strength fit`");
    runStrength(*o, ctx);
  });
}

}  // namespace sccmix::app

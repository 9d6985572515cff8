#include "DesignCommand.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "DataFiles.h"
#include "JsonFile.h"
#include "MixOutput.h"
#include "OptionChecks.h"
#include "RecipeFile.h"
#include "StrengthModelFile.h"
#include "Warnings.h"
#include "core/Errors.h"

namespace sccmix::app {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

/// Re-raises an InputError of a core field under the option's name.
[[noreturn]] void asOption(const core::InputError& e, const std::string& field,
                           const std::string& option) {
  if (e.field() == field) throw core::InputError(option, e.value(), e.limit());
  throw e;
}

/// The grade of --strength-mpa or --class, interpolated between the reference grades.
core::InterpolatedGrade strengthGrade(const DesignCommandOptions& o, const AppContext& ctx) {
  const core::StrengthModels& models = loadStrengthModels(ctx);
  double fck = 0;
  std::string id;
  std::optional<std::string> cls;
  if (!o.strength_class.empty()) {
    try {
      const core::CompressiveClass& c =
          core::findCompressiveClass(models.classes, o.strength_class);
      fck = c.cube_mpa;
      cls = c.name;
      id = c.name;
      std::replace(id.begin(), id.end(), '/', '-');  // ids name files (--out)
    } catch (const core::InputError& e) {
      asOption(e, "strength_class", "--class");
    }
  } else {
    fck = *o.strength_mpa;
    id = "fck" + core::formatNumber(fck);
  }
  try {
    core::InterpolatedGrade g = core::interpolateGrade(
        loadGrades(ctx), fck, models, [&](const std::string& mix) { return loadRecipe(mix, ctx); },
        id);
    g.grade.strength_class = cls;
    return g;
  } catch (const core::InputError& e) {
    asOption(e, "strength_mpa", cls ? "--class" : "--strength-mpa");
  }
}

/// One line on the flow target: the times, where, and the viscosity with its range.
std::string flowTargetText(const DesignCommandOptions& o, const core::FlowTargetViscosity& t) {
  std::string s = "Flow target";
  if (o.target_t500_s) s += " t500 " + fixed(*o.target_t500_s, 2) + " s";
  if (o.target_t400_s) s += " t400 " + fixed(*o.target_t400_s, 2) + " s";
  if (o.target_level_off_s) s += " level-off " + fixed(*o.target_level_off_s, 2) + " s";
  s += " at " + fixed(t.predicted.density_kg_m3, 0) + " kg/m3 and " +
       fixed(t.predicted.yield_stress_pa, 1) + " Pa (" + t.predicted.model + ", " +
       t.predicted.table + "): plastic viscosity " + fixed(t.plastic_viscosity_pa_s, 2) + " Pa s";
  if (t.low_pa_s && t.high_pa_s)
    s += ", one sigma " + fixed(*t.low_pa_s, 2) + "-" + fixed(*t.high_pa_s, 2) + " Pa s" +
         (t.range_clipped ? " (clipped to the sampled viscosities)" : "");
  else
    s += ", uncertainty unknown (" + t.predicted.model + " states none)";
  return s;
}

}  // namespace

std::string predictionSourceText(const core::FlowTimePrediction& p) {
  if (p.model == "monotone" && !p.uncertainty_known)
    return "predictions from table " + p.table + " (* extrapolated beyond the table)";
  return "predictions from " + p.model + " fitted to " + p.table +
         " (± one sd of a new run; * extrapolated beyond the sampled viscosity, density or "
         "yield stress)";
}

core::DesignRequest makeDesignRequest(const DesignCommandOptions& o, const AppContext& ctx,
                                      const Database& db,
                                      std::optional<core::InterpolatedGrade>* interpolated) {
  const int given =
      (o.grade.empty() ? 0 : 1) + (o.strength_mpa ? 1 : 0) + (o.strength_class.empty() ? 0 : 1);
  if (given != 1) throw core::UsageError("design: give one of --grade, --strength-mpa and --class");
  core::DesignRequest rq;
  std::optional<core::InterpolatedGrade> ig;
  if (!o.grade.empty()) {
    try {
      rq.grade = core::findGrade(loadGrades(ctx), o.grade);
    } catch (const core::InputError& e) {
      throw core::InputError("--grade", e.value(),
                             e.limit() +
                                 "; for a strength between the grades give --strength-mpa "
                                 "or --class");
    }
  } else {
    ig = strengthGrade(o, ctx);
    rq.grade = ig->grade;
    rq.min_cube_strength_mpa = ig->target_mean_cube_strength_mpa;
  }
  if (const core::StrengthModels* sm = findStrengthModels(ctx)) rq.strength = *sm;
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
  const FlowSource& flow = loadFlowSource(o.flow, ctx, db);
  rq.correlation = flow.tables.front();
  rq.surrogate = flow.surrogate;
  rq.yield_stress_pa = flow.yield_stress_pa;
  rq.classes = loadClassRules(ctx);
  if (o.target_t500_s || o.target_t400_s || o.target_level_off_s) {
    if (o.target_viscosity_pa_s)
      throw core::UsageError(
          "design: give --target-viscosity or a flow target (--t500, --t400, --level-off), not "
          "both");
    if (rq.grade.fibres_volume_fraction > 0 || o.fibres_volume_fraction.value_or(0) > 0)
      throw core::UsageError(
          "design: a flow target sets the viscosity without fibres; with fibres give "
          "--target-viscosity");
    rq.target_viscosity_pa_s = flowTargetViscosity(o, rq)->plastic_viscosity_pa_s;
  }
  if (interpolated) *interpolated = ig;
  return rq;
}

std::optional<core::FlowTargetViscosity> flowTargetViscosity(const DesignCommandOptions& o,
                                                             const core::DesignRequest& rq) {
  core::FlowTarget target;
  target.t500_s = o.target_t500_s;
  target.t400_s = o.target_t400_s;
  target.level_off_s = o.target_level_off_s;
  if (target.empty() || !rq.surrogate) return std::nullopt;
  if (!rq.reference_mix)
    throw core::UsageError("design: a flow target needs the grade's reference mix (its density)");
  const double rho = core::computeRecipeSummary(*rq.reference_mix).fresh_density_kg_m3;
  try {
    return core::viscosityForFlowTarget(*rq.surrogate, target, rho, rq.yield_stress_pa);
  } catch (const core::InputError& e) {
    if (e.field() == "target_t400_s") asOption(e, e.field(), "--t400");
    if (e.field() == "target_level_off_s") asOption(e, e.field(), "--level-off");
    asOption(e, "target_t500_s", "--target-t500");
  }
}

ordered_json flowTargetJson(const DesignCommandOptions& o, const core::FlowTargetViscosity& t,
                            const core::DesignRequest& rq) {
  auto opt = [](const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(); };
  ordered_json j;
  j["t500_s"] = opt(o.target_t500_s);
  j["t400_s"] = opt(o.target_t400_s);
  j["level_off_s"] = opt(o.target_level_off_s);
  j["density_kg_m3"] = t.predicted.density_kg_m3;
  j["density_source"] = "the grade's reference mix " + rq.grade.reference_mix;
  j["yield_stress_pa"] = t.predicted.yield_stress_pa;
  j["source"] = rq.surrogate->source();
  j["model"] = rq.surrogate->model();
  j["plastic_viscosity_pa_s"] = t.plastic_viscosity_pa_s;
  j["plastic_viscosity_low_pa_s"] = opt(t.low_pa_s);
  j["plastic_viscosity_high_pa_s"] = opt(t.high_pa_s);
  j["uncertainty"] = t.low_pa_s ? "viscosities where chi2 <= chi2_min + 1 (one sigma)"
                                : "unknown: the model states no uncertainty";
  j["range_clipped_to_table"] = t.range_clipped;
  j["chi2"] = t.chi2;
  j["predicted"] = predictionJson(t.predicted);
  return j;
}

ordered_json strengthTargetJson(const core::InterpolatedGrade& g, const DesignCommandOptions& o) {
  ordered_json j;
  j["characteristic_cube_strength_mpa"] = g.characteristic_cube_strength_mpa;
  j["strength_class"] =
      g.grade.strength_class ? ordered_json(*g.grade.strength_class) : ordered_json();
  j["margin_mpa"] = g.margin_mpa;
  j["target_mean_cube_strength_mpa"] = g.target_mean_cube_strength_mpa;
  j["strength_model"] = g.strength_model;
  j["lower_grade"] = g.neighbours.lower->id;
  j["upper_grade"] = g.neighbours.upper->id;
  j["weight_of_upper"] = g.neighbours.weight;
  j["water_to_binder"] = g.grade.water_to_binder;
  j["superplasticiser_to_water"] = g.grade.superplasticiser_to_water;
  j["paste_to_solids"] = g.grade.paste_to_solids;
  j["target_viscosity_source"] =
      o.target_t400_s || o.target_level_off_s
          ? "flow target"
          : (o.target_t500_s ? "--target-t500"
                             : (o.target_viscosity_pa_s ? "--target-viscosity" : "interpolated"));
  j["rule"] = g.rule;
  return j;
}

ordered_json designInputsJson(const DesignCommandOptions& o, const core::DesignRequest& rq) {
  ordered_json j;
  j["grade"] = rq.grade.id;
  j["grade_query"] = o.grade;
  if (o.strength_mpa) j["strength_mpa"] = *o.strength_mpa;
  if (!o.strength_class.empty()) j["strength_class"] = o.strength_class;
  if (o.target_t500_s) j["target_t500_s"] = *o.target_t500_s;
  if (o.target_t400_s) j["target_t400_s"] = *o.target_t400_s;
  if (o.target_level_off_s) j["target_level_off_s"] = *o.target_level_off_s;
  j["target_viscosity_pa_s"] =
      o.target_viscosity_pa_s ? ordered_json(*o.target_viscosity_pa_s) : ordered_json();
  j["count"] = o.count;
  j["fibres_volume_fraction"] =
      o.fibres_volume_fraction ? ordered_json(*o.fibres_volume_fraction) : ordered_json();
  j["objective"] = o.objective;
  j["air_pct"] = o.air_pct;
  j["tolerance_pct"] = o.tolerance_pct;
  j["reference_mix"] = rq.grade.reference_mix;
  j["correlation_table"] = rq.surrogate ? rq.surrogate->source()
                                        : (rq.correlation ? rq.correlation->name : std::string());
  if (rq.surrogate) j["flow_model"] = rq.surrogate->model();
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
  if (m.strength) j["strength"] = strengthPredictionJson(*m.strength);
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
  auto time = [](const std::optional<double>& v, const std::optional<double>& sd,
                 bool extrapolated) {
    return v ? timeWithSd(v, sd, 2) + (extrapolated ? "*" : "") : std::string("-");
  };
  row("t500 (s)", [&](const core::DesignedMix& m) {
    return time(m.predicted.t500_s, m.predicted.t500_sd_s, m.predicted.outputExtrapolated(0));
  });
  row("L-box t200 (s)", [&](const core::DesignedMix& m) {
    return time(m.predicted.t200_s, m.predicted.t200_sd_s, m.predicted.outputExtrapolated(1));
  });
  row("L-box t400 (s)", [&](const core::DesignedMix& m) {
    return time(m.predicted.t400_s, m.predicted.t400_sd_s, m.predicted.outputExtrapolated(2));
  });
  row("L-box level-off (s)", [&](const core::DesignedMix& m) {
    return time(m.predicted.level_off_s, m.predicted.level_off_sd_s,
                m.predicted.outputExtrapolated(3));
  });
  row("EN 206 classes", [](const core::DesignedMix& m) {
    std::string s;
    for (const auto& [f, c] : m.classes.asMap()) s += (s.empty() ? "" : " ") + c;
    return s.empty() ? std::string("-") : s;
  });
  row("cost (EUR/m3)", [](const core::DesignedMix& m) { return fixed(m.cost_eur_m3, 1); });
  row("CO2 (kg/m3)", [](const core::DesignedMix& m) { return fixed(m.co2_kg_m3, 1); });
  if (!r.mixes.front().strength) return t;
  // One figure per cell, so that the table keeps its widths.
  auto strength = [](const core::DesignedMix& m) { return *m.strength; };
  row("cube strength (MPa)",
      [&](const core::DesignedMix& m) { return fixed(strength(m).cube_strength_mpa, 1); });
  row("cube sigma (MPa)", [&](const core::DesignedMix& m) {
    return fixed(strength(m).cube_strength_uncertainty_mpa, 1);
  });
  row("cylinder strength (MPa)",
      [&](const core::DesignedMix& m) { return fixed(strength(m).cylinder_strength_mpa, 1); });
  row("cylinder sigma (MPa)", [&](const core::DesignedMix& m) {
    return fixed(strength(m).cylinder_strength_uncertainty_mpa, 1);
  });
  row("strength class",
      [&](const core::DesignedMix& m) { return strength(m).strength_class.value_or("-"); });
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
      "Design N distinct mixes of a strength grade or any strength (exactly 1 m3) at a target "
      "plastic viscosity");
  auto* grade = cmd->add_option(
      "--grade", o->grade, "Strength grade: 35, 45, 60, 80, 100, 100f, 140, 160 or C50/60-style");
  auto* strength = cmd->add_option("--strength-mpa", o->strength_mpa,
                                   "Any characteristic cube strength f_ck,cube, MPa: the search "
                                   "holds the predicted mean strength >= f_ck + margin")
                       ->check(checks::positive("MPa"));
  auto* cls = cmd->add_option("--class", o->strength_class,
                              "EN 206 compressive-strength class, e.g. C55/67 (its f_ck,cube)");
  grade->excludes(strength)->excludes(cls);
  strength->excludes(cls);
  auto* visc = cmd->add_option("--target-viscosity", o->target_viscosity_pa_s,
                               "Target plastic viscosity without fibres, Pa s (default: the "
                               "grade's, interpolated for --strength-mpa and --class)")
                   ->check(checks::positive("Pa s"));
  cmd->add_option("--t500,--target-t500", o->target_t500_s,
                  "Target slump-flow t500, s: the viscosity the flow-time surrogate gives it at "
                  "the grade's density")
      ->check(checks::positive("s"))
      ->excludes(visc);
  cmd->add_option("--t400", o->target_t400_s, "Target L-box t400, s (with or without --t500)")
      ->check(checks::positive("s"))
      ->excludes(visc);
  cmd->add_option("--level-off", o->target_level_off_s, "Target L-box level-off time, s")
      ->check(checks::positive("s"))
      ->excludes(visc);
  addFlowSourceOptions(*cmd, o->flow);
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
  cmd->add_flag("--verify", o->verify.verify,
                "Run the engine's slump flow (and the L-box with --t400 or --level-off) on each "
                "designed mix and print simulated against predicted times");
  cmd->add_option("--verify-particles", o->verify.particles,
                  "Particles of each verification run (default: the scenes')")
      ->check(checks::integerRange(200, 5000000));
  cmd->add_option("--verify-until", o->verify.until_s,
                  "Each verification run to this simulated time, s (default: its end)")
      ->check(checks::positive("s"));
  cmd->add_flag("--json", o->json, "JSON output");
  cmd->add_option("--out", o->out,
                  "Also write each mix as DIR/<grade>_mix<K>.json and DIR/design.json");
  cmd->callback([o, &ctx] { runDesign(*o, ctx); });
}

DesignRun runDesignSearch(const DesignCommandOptions& o, const AppContext& ctx,
                          const Database& db) {
  DesignRun run;
  run.request = makeDesignRequest(o, ctx, db, &run.interpolated);
  run.inputs = designInputsJson(o, run.request);
  run.result = core::designMixes(run.request);
  run.json = designResultJson(run.result, run.request, run.inputs);
  if (run.interpolated) run.json["strength_target"] = strengthTargetJson(*run.interpolated, o);
  if (const auto ft = flowTargetViscosity(o, run.request))
    run.json["flow_target"] = flowTargetJson(o, *ft, run.request);
  if (!o.flow.tables.empty() || run.request.surrogate->model() != "monotone")
    run.json["flow_source"] = flowSourceJson(loadFlowSource(o.flow, ctx, db));
  return run;
}

ordered_json withDesignId(std::int64_t id, const ordered_json& j) {
  ordered_json out;
  out["design_id"] = "design:" + std::to_string(id);
  for (auto& [k, v] : j.items()) out[k] = v;
  return out;
}

void runDesign(const DesignCommandOptions& o, const AppContext& ctx) {
  if (!o.out.empty()) checkOutputDirectory(o.out, "--out");
  auto db = openProjectDatabase(ctx);
  DesignRun run = runDesignSearch(o, ctx, *db);
  const core::DesignRequest& rq = run.request;
  const std::optional<core::InterpolatedGrade>& ig = run.interpolated;
  const ordered_json& inputs = run.inputs;
  const core::DesignResult& r = run.result;
  ordered_json& j = run.json;
  const std::optional<core::FlowTargetViscosity> ft = flowTargetViscosity(o, rq);
  if (!r.feasible || r.mixes.empty()) {
    if (o.json) std::cout << j.dump(2) << "\n";
    throw core::CommandFailed(infeasibleMessage(r, rq), core::ExitCode::Infeasible);
  }
  // The design and its files are stored all or nothing: the files are staged and renamed
  // into place inside the database transaction, which commits last.
  Database::Transaction tx(*db);
  const std::int64_t id = storeDesign(*db, rq, inputs, j);
  ordered_json out = withDesignId(id, j);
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
  std::optional<DesignVerification> verified;
  if (o.verify.verify) {
    verified = verifyDesign(r, id, o.target_t400_s || o.target_level_off_s, o.verify, ctx);
    out["verification"] = verified->json;
  }
  if (static_cast<int>(r.mixes.size()) < r.requested)
    printWarning(ctx, "found " + std::to_string(r.mixes.size()) + " distinct mixes of the " +
                          std::to_string(r.requested) + " asked for: " + r.info);

  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  if (ig)
    std::cout << "Strength f_ck,cube " << fixed(ig->characteristic_cube_strength_mpa, 1) << " MPa"
              << (ig->grade.strength_class ? " (" + *ig->grade.strength_class + ")" : "")
              << ": target mean " << fixed(ig->target_mean_cube_strength_mpa, 1)
              << " MPa, a constraint of the search (" << ig->strength_model << ")\n"
              << ig->rule << "\n";
  std::cout << "Grade " << rq.grade.id << " (" << rq.grade.cube_strength_mpa
            << " MPa): " << r.mixes.size() << " mixes, objective " << core::toString(rq.objective)
            << ", target "
            << fixed(rq.target_viscosity_pa_s.value_or(rq.grade.target_viscosity_pa_s), 2)
            << " Pa s without fibres; stored as design:" << id << "\n\n";
  if (ft) std::cout << flowTargetText(o, *ft) << "\n\n";
  std::cout << designTable(r).str();
  if (!r.mixes.empty())
    std::cout << "\n" << predictionSourceText(r.mixes.front().predicted) << "\n";
  if (!r.mixes.empty() && r.mixes.front().strength)
    std::cout << "strengths: mean 28-day and 1 sigma by " << r.mixes.front().strength->model
              << " (data/strength_model.json); class: EN 206, f_ck = mean - "
              << fixed(r.mixes.front().strength->margin_mpa, 1) << " MPa\n";
  if (verified) std::cout << "\n" << verified->text;
}

}  // namespace sccmix::app

#include "MixOutput.h"

#include "RecipeFile.h"

#ifndef SCCMIX_VERSION
#define SCCMIX_VERSION "0.0.0"
#endif

namespace sccmix::app {

using nlohmann::ordered_json;

namespace {
ordered_json opt(const std::optional<double>& v) {
  return v ? ordered_json(*v) : ordered_json();
}
}  // namespace

ordered_json predictionJson(const core::FlowTimePrediction& p) {
  ordered_json j;
  j["t500_s"] = opt(p.t500_s);
  j["t200_s"] = opt(p.t200_s);
  j["t400_s"] = opt(p.t400_s);
  j["level_off_s"] = opt(p.level_off_s);
  j["table"] = p.table;
  j["extrapolated"] = p.extrapolated;
  if (p.extrapolated)
    j["table_range_pa_s"] = {p.table_min_viscosity_pa_s, p.table_max_viscosity_pa_s};
  // What the surrogates add (app/FlowSource.h): the model, the query, one sd per time.
  j["model"] = p.model;
  j["t500_sd_s"] = opt(p.t500_sd_s);
  j["t200_sd_s"] = opt(p.t200_sd_s);
  j["t400_sd_s"] = opt(p.t400_sd_s);
  j["level_off_sd_s"] = opt(p.level_off_sd_s);
  j["uncertainty_known"] = p.uncertainty_known;
  j["plastic_viscosity_pa_s"] = p.plastic_viscosity_pa_s;
  j["density_kg_m3"] = p.density_kg_m3;
  j["yield_stress_pa"] = p.yield_stress_pa;
  j["extrapolated_inputs"] = p.extrapolated_inputs;
  j["extrapolated_outputs"] = p.extrapolated_outputs;
  j["inputs_not_modelled"] = p.inputs_not_modelled;
  return j;
}

ordered_json classesJson(const core::FreshClasses& c) {
  ordered_json j = ordered_json::object();
  for (const auto& [fam, cls] : c.asMap()) j[fam] = cls;
  return j;
}

ordered_json recipeJsonWithProvenance(const core::Recipe& recipe, const std::string& method,
                                      const ordered_json& target, const ordered_json& inputs) {
  const nlohmann::json canonical = recipeToJson(recipe);
  ordered_json j;
  for (const char* key : {"schema", "id", "name"})
    if (canonical.contains(key)) j[key] = canonical.at(key);
  for (const auto& [k, v] : canonical.items())
    if (!j.contains(k)) j[k] = ordered_json::parse(v.dump());
  j["provenance"] = {{"tool", std::string("sccmix ") + SCCMIX_VERSION},
                     {"method", method},
                     {"target", target},
                     {"inputs", inputs}};
  return j;
}

core::FreshClasses classesFromPrediction(const core::ClassRules& rules,
                                         const core::FlowTimePrediction& p) {
  core::FreshProperties fp;
  fp.t500_s = p.t500_s;
  return core::classifyFresh(rules, fp);
}

}  // namespace sccmix::app

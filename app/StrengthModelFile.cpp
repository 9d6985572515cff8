#include "StrengthModelFile.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>

#include "JsonFile.h"
#include "RecipeFile.h"
#include "core/Errors.h"

namespace sccmix::app {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

double number(const json& obj, const std::string& key, const std::string& field) {
  if (!obj.contains(key) || !obj.at(key).is_number())
    throw InputError(field + "." + key, obj.contains(key) ? obj.at(key).dump() : "missing",
                     "required number");
  const double v = obj.at(key).get<double>();
  if (!std::isfinite(v)) throw InputError(field + "." + key, obj.at(key).dump(), "must be finite");
  return v;
}

std::string text(const json& obj, const std::string& key) {
  return obj.contains(key) && obj.at(key).is_string() ? obj.at(key).get<std::string>() : "";
}

core::StrengthParameter parameterFromJson(const json& j, const core::StrengthParameter& def,
                                          const std::string& field) {
  if (!j.is_object()) throw InputError(field, j.dump(), "must be an object with a value");
  core::StrengthParameter p = def;
  p.value = number(j, "value", field);
  if (j.contains("fit")) {
    if (!j.at("fit").is_boolean())
      throw InputError(field + ".fit", j.at("fit").dump(), "true or false");
    p.fit = j.at("fit").get<bool>();
  }
  if (j.contains("min")) p.min = number(j, "min", field);
  if (j.contains("max")) p.max = number(j, "max", field);
  if (!(p.min <= p.value && p.value <= p.max))
    throw InputError(field + ".value", core::formatNumber(p.value),
                     "must lie in [min, max] = [" + core::formatNumber(p.min) + ", " +
                         core::formatNumber(p.max) + "]");
  if (j.contains("source")) p.source = text(j, "source");
  return p;
}

core::StrengthFitSummary fitSummaryFromJson(const json& j, const std::string& field) {
  core::StrengthFitSummary s;
  if (!j.is_object()) throw InputError(field, j.dump(), "must be an object (the fit's statistics)");
  s.mixes = static_cast<int>(number(j, "mixes", field));
  s.rms_mpa = number(j, "rms_mpa", field);
  s.residual_sd_mpa = number(j, "residual_sd_mpa", field);
  s.loo_rms_mpa = number(j, "loo_rms_mpa", field);
  const json& range = j.value("calibration_range_mpa", json::array());
  if (!range.is_array() || range.size() != 2 || !range[0].is_number() || !range[1].is_number())
    throw InputError(field + ".calibration_range_mpa", range.dump(), "must be [min, max] in MPa");
  s.min_cube_strength_mpa = range[0].get<double>();
  s.max_cube_strength_mpa = range[1].get<double>();
  for (const auto& n : j.value("covariance_parameters", json::array()))
    s.covariance_parameters.push_back(n.get<std::string>());
  const json& c = j.value("covariance", json::array());
  if (c.size() != s.covariance_parameters.size())
    throw InputError(field + ".covariance", std::to_string(c.size()) + " rows",
                     "must have one row per covariance parameter");
  for (const auto& row : c) {
    if (!row.is_array() || row.size() != s.covariance_parameters.size())
      throw InputError(field + ".covariance", row.dump(), "must be a square matrix");
    std::vector<double> r;
    for (const auto& v : row) r.push_back(v.get<double>());
    s.covariance.push_back(r);
  }
  return s;
}

}  // namespace

core::StrengthModels strengthModelsFromJson(const json& j, const std::string& source,
                                            std::vector<core::CompressiveClass> classes) {
  try {
    core::StrengthModels m;
    m.classes = std::move(classes);
    if (!j.is_object() || !j.contains("models") || !j.at("models").is_object())
      throw InputError("models", "missing", "an object of models by id");
    m.default_model = text(j, "default_model");
    m.margin_mpa = number(j, "margin_mpa", "strength_model");
    if (!(m.margin_mpa >= 0))
      throw InputError("margin_mpa", core::formatNumber(m.margin_mpa), "must be >= 0 MPa");
    m.margin_reason = text(j, "margin_reason");
    for (const auto& id : j.value("calibration_mixes", json::array()))
      m.calibration_mixes.push_back(id.get<std::string>());
    for (const auto& [id, mj] : j.at("models").items()) {
      const std::string f = "models." + id;
      core::CalibratedStrengthModel c;
      c.model = core::makeStrengthModel(id);
      const json& pj = mj.value("parameters", json::object());
      for (const auto& def : c.model->defaultParameters()) {
        if (!pj.contains(def.name))
          throw InputError(f + ".parameters." + def.name, "missing", "give its value");
        c.parameters.push_back(
            parameterFromJson(pj.at(def.name), def, f + ".parameters." + def.name));
      }
      c.fit = fitSummaryFromJson(mj.value("fit", json()), f + ".fit");
      m.models.push_back(std::move(c));
    }
    if (m.default_model.empty() && !m.models.empty())
      m.default_model = m.models.front().model->id();
    m.get();  // the default model exists
    return m;
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.field(), e.value(), e.limit());
  } catch (const json::exception& e) {
    throw InputError(source, "malformed", e.what());
  }
}

const std::vector<core::CompressiveClass>& loadCompressiveClasses(const AppContext& ctx) {
  static std::map<std::string, std::unique_ptr<std::vector<core::CompressiveClass>>> cache;
  auto& slot = cache[ctx.dataDir()];
  if (slot) return *slot;
  const fs::path path = fs::path(ctx.dataDir()) / "classes.json";
  auto out = std::make_unique<std::vector<core::CompressiveClass>>(core::en206CompressiveClasses());
  if (fs::exists(path)) {
    const json j = readJsonFile(path.string(), "class file");
    if (j.contains("compressive_strength_classes")) {
      out->clear();
      int i = 0;
      for (const auto& c : j.at("compressive_strength_classes")) {
        const std::string f =
            path.string() + ": compressive_strength_classes[" + std::to_string(i++) + "]";
        out->push_back({text(c, "name"), number(c, "cylinder_mpa", f), number(c, "cube_mpa", f)});
      }
      try {
        core::validateCompressiveClasses(*out);
      } catch (const InputError& e) {
        throw InputError(path.string() + ": " + e.field(), e.value(), e.limit());
      }
    }
  }
  slot = std::move(out);
  return *slot;
}

const core::StrengthModels* findStrengthModels(const AppContext& ctx) {
  static std::map<std::string, std::unique_ptr<core::StrengthModels>> cache;
  const fs::path path = fs::path(ctx.dataDir()) / "strength_model.json";
  auto it = cache.find(ctx.dataDir());
  if (it != cache.end()) return it->second.get();
  std::unique_ptr<core::StrengthModels> m;
  if (fs::exists(path))
    m = std::make_unique<core::StrengthModels>(strengthModelsFromJson(
        readJsonFile(path.string(), "strength model"), path.string(), loadCompressiveClasses(ctx)));
  return (cache[ctx.dataDir()] = std::move(m)).get();
}

const core::StrengthModels& loadStrengthModels(const AppContext& ctx) {
  const core::StrengthModels* m = findStrengthModels(ctx);
  if (!m)
    throw core::FileError(
        "no strength model: " + (fs::path(ctx.dataDir()) / "strength_model.json").string() +
        " is missing; write one with `sccmix strength fit --out FILE`");
  return *m;
}

std::vector<core::StrengthSample> loadCalibrationSamples(const std::vector<std::string>& ids,
                                                         const AppContext& ctx) {
  const std::vector<std::string> list = ids.empty() ? referenceMixIds(ctx) : ids;
  std::vector<core::StrengthSample> out;
  for (const auto& id : list) {
    const core::Recipe r = loadRecipe(id, ctx);
    if (!r.cube_strength_mpa) {
      if (ids.empty()) continue;  // a reference mix without a measured strength
      throw InputError(id + ".cube_strength_mpa", "missing",
                       "a calibration mix needs its measured cube strength");
    }
    out.push_back({r.id.empty() ? id : r.id, core::strengthCompositionOf(r), *r.cube_strength_mpa});
  }
  return out;
}

ordered_json fittedModelJson(const core::StrengthModel& model, const core::StrengthFitResult& fit,
                             const std::vector<core::StrengthSample>& samples) {
  ordered_json j;
  j["title"] = model.title();
  j["equation"] = model.equation();
  ordered_json params;
  for (size_t i = 0; i < fit.parameters.size(); ++i) {
    const auto& p = fit.parameters[i];
    ordered_json pj;
    pj["value"] = p.value;
    pj["fit"] = p.fit;
    pj["min"] = p.min;
    pj["max"] = p.max;
    pj["unit"] = p.unit;
    pj["source"] = p.source;
    pj["standard_error"] =
        std::isnan(fit.standard_errors[i]) ? ordered_json() : ordered_json(fit.standard_errors[i]);
    pj["at_bound"] = static_cast<bool>(fit.at_bound[i]);
    params[p.name] = pj;
  }
  j["parameters"] = params;
  const core::StrengthFitSummary& s = fit.summary;
  ordered_json fj;
  fj["mixes"] = s.mixes;
  fj["rms_mpa"] = s.rms_mpa;
  fj["residual_sd_mpa"] = s.residual_sd_mpa;
  fj["loo_rms_mpa"] = s.loo_rms_mpa;
  fj["calibration_range_mpa"] = {s.min_cube_strength_mpa, s.max_cube_strength_mpa};
  fj["covariance_parameters"] = s.covariance_parameters;
  fj["covariance"] = s.covariance;
  ordered_json res, loo;
  for (size_t k = 0; k < samples.size(); ++k) {
    res[samples[k].id] = fit.residuals_mpa[k];
    loo[samples[k].id] = fit.loo_errors_mpa[k];
  }
  fj["residuals_mpa"] = res;
  fj["loo_errors_mpa"] = loo;
  j["fit"] = fj;
  return j;
}

ordered_json strengthPredictionJson(const core::StrengthPrediction& p) {
  ordered_json j;
  j["model"] = p.model;
  j["cube_strength_mpa"] = p.cube_strength_mpa;
  j["cube_strength_uncertainty_mpa"] = p.cube_strength_uncertainty_mpa;
  j["cylinder_strength_mpa"] = p.cylinder_strength_mpa;
  j["cylinder_strength_uncertainty_mpa"] = p.cylinder_strength_uncertainty_mpa;
  j["characteristic_cube_strength_mpa"] = p.characteristic_cube_strength_mpa;
  j["characteristic_cylinder_strength_mpa"] = p.characteristic_cylinder_strength_mpa;
  j["margin_mpa"] = p.margin_mpa;
  j["strength_class"] = p.strength_class ? ordered_json(*p.strength_class) : ordered_json();
  j["extrapolated"] = p.extrapolated;
  if (!p.notes.empty()) j["notes"] = p.notes;
  return j;
}

}  // namespace sccmix::app
